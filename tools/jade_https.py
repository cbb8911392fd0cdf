#!/usr/bin/env python3
"""Opt-in check and benchmark (not run by CI): coral and JADE over HTTPS with client
certificates and friend lists on both sides (issue 33, part 2).

    tools/jade_https.py JADE_HOME [--build build] [--count 500]

JADE_HOME holds a JADE built from its public source (4.6.5 tested, EnFlexIT/JADE): jade.jar (or
lib/jade.jar) and src/examples/PingAgent/PingAgent.java, compiled here with tools/jade/Pinger.java
into a temporary folder. Nothing of JADE is copied into this repository.

A throw-away PKI (apps/tls_support.py): JADE shows `server` (signed by the test CA) from a PKCS12
keystore, coral shows the self-signed `friend`; JADE's friend list (a JKS made with keytool) holds
both, coral's (--tls-friends, PEM) too; `stranger` is on neither. JADE runs its HTTPS MTP with
jade_mtp_http_https_needClientAuth yes and FriendListAuthentication (the README's "TLS with
JADE" shows the set-up); coral with --tls-require-client.

Checks: `coral acl send` to JADE's PingAgent over HTTPS (pong); JADE's Pinger to coral's ping
agent over HTTPS (no request lost); `coral robot --jade-df` registering in JADE's DF over HTTPS
and deregistering when it leaves; a coral client showing `stranger` is refused by JADE; coral
refuses JADE's certificate when it is not on coral's friend list, as a sender (naming it) and as
an ACC (JADE's requests are lost and coral's log names the certificate). Then request→inform
round trips (COUNT pings, p50/p99 µs, round trips/s) coral → JADE, JADE → coral, JADE → JADE and
coral → coral, over HTTPS and over plain HTTP, in the same run (a second JADE and coral serve
plain HTTP: JADE cannot mix http and https MTPs in one JVM). Exit status 1 when a check fails.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "apps"))
from mosquitto_support import free_port  # noqa: E402
from tls_support import make_pki  # noqa: E402

PASS = "changeit"


def wait_for(path, text, seconds=90):
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        if os.path.exists(path) and text in open(path, errors="replace").read():
            return True
        time.sleep(0.2)
    return False


class Setup:
    def __init__(self, jade_home, build, work):
        self.work = work
        jar = next((j for j in (f"{jade_home}/jade.jar", f"{jade_home}/lib/jade.jar")
                    if os.path.exists(j)), None)
        if not jar:
            sys.exit(f"no jade.jar in {jade_home} or {jade_home}/lib")
        classes = os.path.join(work, "classes")
        os.makedirs(classes)
        subprocess.run(["javac", "-nowarn", "-cp", jar, "-d", classes,
                        f"{jade_home}/src/examples/PingAgent/PingAgent.java",
                        os.path.join(HERE, "jade", "Pinger.java")], check=True)
        self.cp = f"{jar}:{classes}"
        self.coral = os.path.join(build, "coral")
        self.ping_bench = os.path.join(build, "bench", "http_ping_bench")
        self.pki = make_pki(work)
        jade_crt, jade_key = self.pki("server")
        self.keystore = os.path.join(work, "jade.p12")
        subprocess.run(["openssl", "pkcs12", "-export", "-name", "jade", "-inkey", jade_key, "-in",
                        jade_crt, "-out", self.keystore, "-passout", f"pass:{PASS}"], check=True)
        self.friends_jks = os.path.join(work, "friends.jks")
        for alias, name in (("coral", "friend"), ("jade", "server")):
            subprocess.run(["keytool", "-importcert", "-noprompt", "-alias", alias, "-file",
                            self.pki(name)[0], "-keystore", self.friends_jks, "-storetype", "JKS",
                            "-storepass", PASS], check=True, capture_output=True)
        self.friends_pem = os.path.join(work, "friends.pem")  # coral's: its own and JADE's
        with open(self.friends_pem, "w") as out:
            for name in ("friend", "server"):
                out.write(open(self.pki(name)[0]).read())
        self.procs = []

    def jade(self, platform, url, agents, log):
        """A JADE main container on 127.0.0.1 with one MTP at `url` (https: client auth)."""
        command = ["java", "-cp", self.cp, "jade.Boot", "-host", "127.0.0.1", "-local-host",
                   "127.0.0.1", "-port", str(free_port()), "-platform-id", platform,
                   "-jade_imtp_leap_JICP_JICPServer_acceptlocalhostonly", "true",
                   "-mtps", f"jade.mtp.http.MessageTransportProtocol({url})",
                   "-jade_core_messaging_MessageManager_enablemultipledelivery", "false"]
        if url.startswith("https"):
            command += ["-jade_mtp_http_https_keyStoreFile", self.keystore,
                        "-jade_mtp_http_https_keyStorePass", PASS,
                        "-jade_mtp_http_https_needClientAuth", "yes",
                        "-jade_mtp_http_https_trustManagerClass",
                        "jade.mtp.http.https.FriendListAuthentication",
                        "-jade_mtp_http_https_friendListFile", self.friends_jks,
                        "-jade_mtp_http_https_friendListFilePass", PASS]
        command += ["-agents", agents]
        return subprocess.Popen(command, stdout=open(log, "w"), stderr=subprocess.STDOUT)

    def coral_tls(self, name="friend", friends=None):
        crt, key = self.pki(name)
        return ["--tls-cert", crt, "--tls-key", key, "--tls-friends", friends or self.friends_pem]

    def start_jade(self, platform, scheme):
        url = f"{scheme}://127.0.0.1:{free_port()}/acc"
        log = os.path.join(self.work, f"{platform}.log")
        self.procs.append(self.jade(platform, url, "ping:examples.PingAgent.PingAgent", log))
        if not wait_for(log, "is ready"):
            sys.exit(f"JADE {platform} did not start: {open(log).read()[-2000:]}")
        return url

    def start_coral(self, name, tls):
        port = free_port()
        log = os.path.join(self.work, f"{name}.log")
        p = subprocess.Popen([self.coral, "platform", "main", "--name", name, "--http",
                              f"127.0.0.1:{port}", *tls], stdin=subprocess.PIPE,
                             stdout=open(log, "w"), stderr=subprocess.STDOUT)
        self.procs.append(p)
        if not wait_for(log, "ready platform"):
            sys.exit(f"coral {name} did not start: {open(log).read()}")
        return f"{'https' if tls else 'http'}://127.0.0.1:{port}/acc", log

    def pinger(self, target, url, count, https):
        """JADE's side: a fresh JADE platform whose Pinger sends COUNT requests; its JSON line."""
        log = os.path.join(self.work, "pinger.log")
        own = f"{'https' if https else 'http'}://127.0.0.1:{free_port()}/acc"
        p = self.jade("other", own, f"pinger:Pinger({target},{url},{count},1)", log)
        p.wait(timeout=600)
        lines = [line for line in open(log, errors="replace") if line.startswith("{")]
        return json.loads(lines[-1]) if lines else {"failed": count, "log": open(log).read()[-800:]}

    def bench(self, target, url, count, tls):
        env = dict(os.environ)
        if tls:
            env.update(CORAL_TLS_CERT=self.pki("friend")[0], CORAL_TLS_KEY=self.pki("friend")[1],
                       CORAL_TLS_FRIENDS=self.friends_pem)
        r = subprocess.run([self.ping_bench, target, url, str(count), "1", "20"], capture_output=True,
                           text=True, env=env, timeout=600)
        return json.loads(r.stdout) if r.stdout.startswith("{") else {"failed": count,
                                                                       "err": r.stderr[-800:]}

    def send(self, to, tls, timeout=15):
        return subprocess.run([self.coral, "acl", "send", "--to", to, "--content", "ping",
                               "--timeout", str(timeout), *tls], capture_output=True, text=True,
                              errors="replace",
                              timeout=120)

    def df_search(self, url, kind):
        """The agents of service type `kind` in JADE's DF at `url`, asked over HTTPS."""
        content = ("((action (agent-identifier :name df@jadeplat) (search (df-agent-description "
                   f":services (set (service-description :type {kind}))) "
                   "(search-constraints :max-results -1))))")
        r = subprocess.run([self.coral, "acl", "send", "--to", f"df@jadeplat,{url}", "--language",
                            "fipa-sl0", "--ontology", "FIPA-Agent-Management", "--protocol",
                            "fipa-request", "--content", content, *self.coral_tls()],
                           capture_output=True, text=True, errors="replace", timeout=60)
        return r.stdout

    def close(self):
        for p in self.procs:
            if p.poll() is None:
                p.terminate()
        for p in self.procs:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("jade_home")
    parser.add_argument("--build", default="build")
    parser.add_argument("--count", type=int, default=500)
    args = parser.parse_args()
    failed = []

    def check(ok, what, detail=""):
        print(("ok    " if ok else "FAIL  ") + what + ("" if ok else f": {detail}"), flush=True)
        if not ok:
            failed.append(what)

    with tempfile.TemporaryDirectory(prefix="coral-jade-https-") as work:
        s = Setup(os.path.abspath(args.jade_home), os.path.abspath(args.build), work)
        try:
            jade_https = s.start_jade("jadeplat", "https")
            coral_https, coral_log = s.start_coral("coral", s.coral_tls())
            print(f"JADE at {jade_https}; coral at {coral_https}", flush=True)
            r = s.send(f"ping@jadeplat,{jade_https}", s.coral_tls())
            check(r.returncode == 0 and "pong" in r.stdout, "coral acl send → JADE's PingAgent over "
                  "HTTPS, client certificates both ways", r.stdout + r.stderr)
            o = s.pinger("ping@coral", coral_https, 20, True)
            check(o.get("failed") == 0 and o.get("count") == 20,
                  "JADE's Pinger → coral's ping agent over HTTPS: 20 of 20", o)
            r = s.send(f"ping@jadeplat,{jade_https}", s.coral_tls("stranger"))
            check(r.returncode == 1 and "refused this side's certificate" in r.stdout + r.stderr,
                  "JADE refuses a coral client whose certificate is not on its friend list",
                  r.stdout + r.stderr)
            only_coral = s.pki("friend")[0]  # a friend list without JADE's certificate
            r = s.send(f"ping@jadeplat,{jade_https}", s.coral_tls(friends=only_coral))
            check(r.returncode == 1 and "(CN=server) is not on the friend list" in r.stdout,
                  "coral's sender refuses JADE's certificate when it is not on coral's friend list",
                  r.stdout + r.stderr)
            closed_url, closed_log = s.start_coral("closed", s.coral_tls(friends=only_coral))
            o = s.pinger("ping@closed", closed_url, 3, True)
            text = open(closed_log).read()
            check(o.get("failed") == 3 and "(CN=server) is not on the friend list" in text,
                  "coral's ACC refuses JADE's certificate when it is not on coral's friend list",
                  (o, text[-600:]))

            robot = subprocess.Popen(
                [s.coral, "robot", "--jade-df", f"df@jadeplat,{jade_https}", "--http",
                 f"127.0.0.1:{free_port()}", "--robot", "0", "--simulated", *s.coral_tls(),
                 "--tls-require-client"], stdin=subprocess.PIPE, stdout=subprocess.DEVNULL,
                stderr=subprocess.PIPE, text=True)
            end = time.monotonic() + 60
            while "robot0@coral" not in s.df_search(jade_https, "robot") and time.monotonic() < end:
                time.sleep(0.5)
            found = "robot0@coral" in s.df_search(jade_https, "robot")
            robot.stdin.close()  # it leaves: it deregisters from JADE's DF, over HTTPS
            robot.wait(timeout=30)
            gone = "robot0@coral" not in s.df_search(jade_https, "robot")
            check(found and gone, "coral robot --jade-df registers in JADE's DF over HTTPS (JADE's DF "
                  "answers coral's HTTPS ACC) and deregisters when it leaves",
                  (found, gone, robot.stderr.read()[-600:]))

            jade_http = s.start_jade("jadeplain", "http")
            coral_http, _ = s.start_coral("plain", [])
            print(f"\n== request→inform round trips, {args.count} pings, 1 in flight "
                  "(p50/p99 µs, round trips/s)", flush=True)
            rows = []
            for label, https, run in (
                    ("coral → JADE", True, lambda: s.bench("ping@jadeplat", jade_https, args.count, True)),
                    ("coral → JADE", False, lambda: s.bench("ping@jadeplain", jade_http, args.count, False)),
                    ("JADE → coral", True, lambda: s.pinger("ping@coral", coral_https, args.count, True)),
                    ("JADE → coral", False, lambda: s.pinger("ping@plain", coral_http, args.count, False)),
                    ("JADE → JADE", True, lambda: s.pinger("ping@jadeplat", jade_https, args.count, True)),
                    ("JADE → JADE", False, lambda: s.pinger("ping@jadeplain", jade_http, args.count, False)),
                    ("coral → coral", True, lambda: s.bench("ping@coral", coral_https, args.count, True)),
                    ("coral → coral", False, lambda: s.bench("ping@plain", coral_http, args.count, False))):
                o = run()
                rows.append((label, https, o))
                print(f"{label:14s} {'HTTPS' if https else 'HTTP ':5s} "
                      f"{o.get('p50_us', '-')}/{o.get('p99_us', '-')} µs  "
                      f"{o.get('msgs_per_s', '-')}/s  failed {o.get('failed')}", flush=True)
                check(o.get("failed") == 0, f"{label} {'HTTPS' if https else 'HTTP'}: no request lost", o)
        finally:
            s.close()
    print("\nall checks passed" if not failed else f"\n{len(failed)} checks failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
