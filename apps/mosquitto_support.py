"""A private Mosquitto broker for the CLI tests (platform_cli_test, demo_cli_test): its own config
file and persistence in a temporary directory, 127.0.0.1 on a free port, optional users and TLS
(a CA and a server certificate made by the openssl command); stopped by PID."""
import os
import signal
import socket
import subprocess
import tempfile
import time

DEADLINE = 30.0


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_until(condition, timeout=DEADLINE, what="condition"):
    end = time.monotonic() + timeout
    while not condition():
        if time.monotonic() > end:
            raise AssertionError("timed out waiting for " + what)
        time.sleep(0.01)  # Polling a condition with a deadline, not synchronization by sleep.


class Broker:
    """mosquitto with its own config file, on a free port; stopped by PID."""

    def __init__(self, users=None, tls=False):
        self.dir = tempfile.TemporaryDirectory(prefix="coral-broker-")
        self.tls = tls
        self.port = free_port()
        conf = os.path.join(self.dir.name, "mosquitto.conf")
        lines = [f"listener {self.port} 127.0.0.1", "persistence true",
                 f"persistence_location {self.dir.name}/", "autosave_interval 0",
                 "max_queued_messages 0", f"log_dest file {self.dir.name}/mosquitto.log"]
        if os.geteuid() == 0:
            lines.append("user root")
        if users:
            pw = os.path.join(self.dir.name, "passwords")
            with open(pw, "w") as f:
                for user, password in users.items():
                    f.write(f"{user}:{password}\n")
            subprocess.run(["mosquitto_passwd", "-U", pw], check=True)
            lines += ["allow_anonymous false", f"password_file {pw}"]
        else:
            lines.append("allow_anonymous true")
        if tls:
            lines += self._certificates()
        with open(conf, "w") as f:
            f.write("\n".join(lines) + "\n")
        self.conf = conf
        self.proc = None
        self.start()

    def _certificates(self):
        """A CA and a server certificate for 127.0.0.1 signed by it (openssl command)."""
        d = self.dir.name
        self.ca_file = os.path.join(d, "ca.crt")
        ec = ["-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-nodes"]
        run = lambda *a: subprocess.run(["openssl", *a], check=True, capture_output=True)
        run("req", "-x509", *ec, "-days", "1", "-subj", "/CN=coral-test-ca",
            "-keyout", f"{d}/ca.key", "-out", self.ca_file)
        run("req", *ec, "-subj", "/CN=127.0.0.1", "-keyout", f"{d}/server.key",
            "-out", f"{d}/server.csr")
        with open(f"{d}/server.ext", "w") as f:
            f.write("subjectAltName=IP:127.0.0.1\n")
        run("x509", "-req", "-in", f"{d}/server.csr", "-CA", self.ca_file, "-CAkey",
            f"{d}/ca.key", "-CAcreateserial", "-days", "1", "-extfile", f"{d}/server.ext",
            "-out", f"{d}/server.crt")
        return [f"cafile {self.ca_file}", f"certfile {d}/server.crt", f"keyfile {d}/server.key"]

    @property
    def url(self):
        return f"{'ssl' if self.tls else 'tcp'}://127.0.0.1:{self.port}"

    def start(self):
        self.proc = subprocess.Popen(["mosquitto", "-c", self.conf])

        def listening():
            assert self.proc.poll() is None, "mosquitto exited at start"
            try:
                socket.create_connection(("127.0.0.1", self.port), 0.2).close()
                return True
            except OSError:
                return False
        wait_until(listening, what="mosquitto to listen")

    def stop(self):
        if self.proc and self.proc.poll() is None:
            os.kill(self.proc.pid, signal.SIGTERM)
            self.proc.wait(timeout=20)
        self.proc = None

    def close(self):
        self.stop()
        self.dir.cleanup()
