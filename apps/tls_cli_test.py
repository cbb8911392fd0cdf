#!/usr/bin/env python3
"""CLI tests of TLS on the ACC (issue 33, part 1): `coral platform main --http … --tls-*` and
`coral acl send --tls-*`, and the dashboard of `--web` over HTTPS behind `--web-token`, over real
sockets with a throw-away PKI (tls_support.py).

argv[1] = the coral binary. Two HTTPS platforms that require each other's client certificates
exchange request→inform; `coral acl send` reaches one with a trusted certificate and is refused
with a stranger's, naming why; a client without a certificate is refused the handshake; an ACC
beyond loopback says whether it is authenticated; wrong TLS options exit 2 naming the option.
"""
import os
import ssl
import subprocess
import sys
import tempfile
import unittest
import urllib.error
import urllib.request

from mosquitto_support import free_port
from platform_cli_test import Coral
from tls_support import make_pki

CORAL = sys.argv[1] if len(sys.argv) > 1 else "build/coral"


class TlsCliTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = tempfile.TemporaryDirectory()
        cls.pki = staticmethod(make_pki(cls.folder.name))

    @classmethod
    def tearDownClass(cls):
        cls.folder.cleanup()

    def setUp(self):
        self.procs = []

    def tearDown(self):
        for p in self.procs:
            p.quit()

    def tls(self, name, *, ca=True, require=True, friends=None):
        crt, key = self.pki(name)
        args = ["--tls-cert", crt, "--tls-key", key]
        if ca:
            args += ["--tls-ca", self.pki("ca")[0]]
        if friends:
            args += ["--tls-friends", self.pki(friends)[0]]
        return args + (["--tls-require-client"] if require else [])

    def platform(self, name, *args):
        port = free_port()
        p = Coral("main", "--name", name, "--http", f"127.0.0.1:{port}", *args)
        self.procs.append(p)
        p.expect(rf"^ready platform {name} .*http https://127.0.0.1:{port}/acc")
        return p, f"https://127.0.0.1:{port}/acc"

    def send(self, to, *args):
        return subprocess.run([CORAL, "acl", "send", "--to", to, "--content", "ping", "--timeout",
                               "20", *args], capture_output=True, text=True, timeout=60)

    def test_two_https_platforms_that_require_client_certificates(self):
        b, b_url = self.platform("B", *self.tls("server"))
        a, _ = self.platform("A", *self.tls("client"))
        self.assertEqual(a.request(f"ping@B,{b_url}", "ping").groups(), ("inform", "pong"))
        # The answer came back to A's HTTPS ACC, which requires B's certificate in turn.
        self.assertEqual(a.request(f"ping@B,{b_url}", "ping").groups(), ("inform", "pong"))

    def test_acl_send_over_https_with_a_trusted_and_a_stranger_certificate(self):
        b, b_url = self.platform("B", *self.tls("server", friends="friend"))
        r = self.send(f"ping@B,{b_url}", *self.tls("friend", require=False))
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("pong", r.stdout)
        r = self.send(f"ping@B,{b_url}", *self.tls("stranger", require=False))
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertIn("the peer refused this side's certificate", r.stdout + r.stderr)
        b.quit()
        self.assertIn("(CN=stranger) is not trusted", b.proc.stderr.read())

    def test_a_client_without_a_certificate_is_refused_the_handshake(self):
        _, b_url = self.platform("B", *self.tls("server"))
        context = ssl.create_default_context(cafile=self.pki("ca")[0])
        with self.assertRaises((ssl.SSLError, urllib.error.URLError, ConnectionResetError)):
            urllib.request.urlopen(b_url, context=context, timeout=20).read()
        context.load_cert_chain(*self.pki("client"))
        with self.assertRaises(urllib.error.HTTPError) as e:  # in, and told the ACC takes POST
            urllib.request.urlopen(b_url, context=context, timeout=20)
        self.assertEqual(e.exception.code, 405)

    def test_an_acc_beyond_loopback_says_whether_it_is_authenticated(self):
        for require, said in ((False, "is HTTPS without required client certificates and "
                               "unauthenticated"), (True, None)):
            port = free_port()
            p = Coral("main", "--http", f"0.0.0.0:{port}", *self.tls("server", require=require))
            self.procs.append(p)
            p.expect(r"^ready platform coral")
            p.quit()
            err = p.proc.stderr.read()
            if said:
                self.assertIn(f"the ACC at https://0.0.0.0:{port}/acc {said}", err)
            else:
                self.assertNotIn("unauthenticated", err)

    def test_the_dashboard_over_https_behind_its_token(self):
        token = os.path.join(self.folder.name, "web.token")
        with open(token, "w") as f:
            f.write("s3cret-token-for-the-test\n")
        port = free_port()
        p = Coral("main", "--web", f"127.0.0.1:{port}", "--web-token", token,
                  *self.tls("server", ca=False, require=False))
        self.procs.append(p)
        p.expect(rf"^dashboard https://127.0.0.1:{port}/")
        context = ssl.create_default_context(cafile=self.pki("ca")[0])
        url = f"https://127.0.0.1:{port}/api/platform"
        with self.assertRaises(urllib.error.HTTPError) as e:
            urllib.request.urlopen(url, context=context, timeout=20)
        self.assertEqual(e.exception.code, 401)
        request = urllib.request.Request(url, headers={
            "Authorization": "Bearer s3cret-token-for-the-test"})
        with urllib.request.urlopen(request, context=context, timeout=20) as r:
            self.assertIn('"containers"', r.read().decode())
        with open(token, "w") as f:
            f.write("short\n")
        for args, said in ((["--web", "127.0.0.1:0", "--web-token", token], "at least 8 are needed"),
                           (["--web-token", token], "give --web too")):
            r = subprocess.run([CORAL, "platform", "main", *args], capture_output=True, text=True,
                               timeout=60)
            self.assertEqual(r.returncode, 2, f"{args}: {r.stderr}")
            self.assertIn(said, r.stderr, args)

    def test_wrong_tls_options_exit_2_naming_the_option(self):
        crt, key = self.pki("server")
        ca = self.pki("ca")[0]
        http = ["--http", f"127.0.0.1:{free_port()}"]
        for args, said in (
                ([*http, "--tls-cert", crt], "--tls-cert and --tls-key go together"),
                ([*http, "--tls-cert", crt, "--tls-key", self.pki("client")[1]],
                 "does not match the certificate"),
                ([*http, "--tls-cert", key, "--tls-key", key], "holds no PEM certificate"),
                ([*http, "--tls-cert", crt, "--tls-key", key, "--tls-require-client"],
                 "none is trusted"),
                (["--tls-cert", crt, "--tls-key", key], "give one of them"),
                ([*http, "--tls-require-client", "--tls-ca", ca], "--tls-require-client guards"),
                ([*http, "--tls-ca", "/nonexistent.pem"], "--tls-ca")):
            r = subprocess.run([CORAL, "platform", "main", *args], capture_output=True, text=True,
                               timeout=60)
            self.assertEqual(r.returncode, 2, f"{args}: {r.stderr}")
            self.assertIn(said, r.stderr, args)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]])
