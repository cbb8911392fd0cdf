#!/usr/bin/env python3
"""coral web: argument errors exit 2, the served views over HTTP, 400 for bad query parameters,
and a stop on SIGTERM. argv[1] = the coral binary."""
import json
import re
import signal
import subprocess
import sys
import time
import unittest
import urllib.error
import urllib.request

CORAL = sys.argv[1] if len(sys.argv) > 1 else "build/coral"


class WebCommandTest(unittest.TestCase):
    def run_coral(self, *args):
        return subprocess.run([CORAL, "web", *args], capture_output=True, text=True, timeout=30)

    def test_bad_arguments_exit_2(self):
        for args, says in [(["--web", "localhost"], "HOST:PORT"), (["--web", "h:99999"], "HOST:PORT"),
                           (["--runs", "/no/such/run"], "no such directory"), (["--robots", "0"], "1 to 6")]:
            result = self.run_coral(*args, "--duration", "0.1")
            self.assertEqual(result.returncode, 2, (args, result.stderr))
            self.assertIn(says, result.stderr, args)

    def test_serves_views_and_rejects_bad_queries(self):
        server = subprocess.Popen([CORAL, "web", "--web", "127.0.0.1:0", "--showcase"],
                                  stdout=subprocess.PIPE, text=True)
        try:
            line = server.stdout.readline()
            match = re.match(r"dashboard (http://127\.0\.0\.1:\d+/)", line)
            self.assertTrue(match, line)
            url = match.group(1)
            with urllib.request.urlopen(url + "api/platform", timeout=5) as response:
                view = json.load(response)
            self.assertEqual(view["name"], "coral")
            deadline = time.monotonic() + 10
            acts = []
            while time.monotonic() < deadline and "inform" not in acts:
                with urllib.request.urlopen(url + "api/messages", timeout=5) as response:
                    acts = [m["performative"] for m in json.load(response)["messages"]]
                time.sleep(0.05)
            self.assertIn("inform", acts)
            for query in ["api/messages?limit=abc", "api/runs?episodes_per_block=-1", "events?after=x"]:
                with self.assertRaises(urllib.error.HTTPError) as caught:
                    urllib.request.urlopen(url + query, timeout=5)
                self.assertEqual(caught.exception.code, 400, query)
                self.assertIn("must be an integer", caught.exception.read().decode(), query)
            server.send_signal(signal.SIGTERM)
            self.assertEqual(server.wait(timeout=10), 0)
            self.assertIn("stopped", server.stdout.read())
        finally:
            if server.poll() is None:
                server.kill()
                server.wait()
            server.stdout.close()


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
