"""A throw-away PKI for the CLI tests of TLS (made with the `openssl` command, EC P-256 keys,
valid for a day): a CA, `server` and `client` certificates it signed, and the self-signed
`friend` and `stranger` — each for 127.0.0.1 and localhost. As net/testing/test_pki.h."""
import os
import subprocess

KEY = ["-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-nodes"]
NAMES = "subjectAltName=IP:127.0.0.1,DNS:localhost"


def _openssl(*args):
    subprocess.run(["openssl", *args], check=True, capture_output=True, timeout=60)


def make_pki(folder):
    """Makes NAME.crt and NAME.key in `folder` for ca, server, client, friend, stranger; returns a
    function name → (crt, key)."""
    path = lambda name, ext: os.path.join(folder, f"{name}.{ext}")
    _openssl("req", "-x509", *KEY, "-days", "1", "-subj", "/CN=coral-test-ca",
             "-keyout", path("ca", "key"), "-out", path("ca", "crt"))
    with open(os.path.join(folder, "names.ext"), "w") as f:
        f.write(NAMES + "\n")
    for who in ("server", "client"):
        _openssl("req", *KEY, "-subj", f"/CN={who}", "-keyout", path(who, "key"),
                 "-out", path(who, "csr"))
        _openssl("x509", "-req", "-in", path(who, "csr"), "-CA", path("ca", "crt"), "-CAkey",
                 path("ca", "key"), "-CAcreateserial", "-days", "1", "-out", path(who, "crt"),
                 "-extfile", os.path.join(folder, "names.ext"))
    for who in ("friend", "stranger"):
        _openssl("req", "-x509", *KEY, "-days", "1", "-subj", f"/CN={who}", "-addext", NAMES,
                 "-keyout", path(who, "key"), "-out", path(who, "crt"))
    return lambda name: (path(name, "crt"), path(name, "key"))
