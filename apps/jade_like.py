"""A stand-in for a JADE 4.6.5 platform on 127.0.0.1, for the CLI tests: an ACC that answers and
sends exactly the bytes JADE does (FIPA.md; transport/testing/jade_peer.h for the C++ twin).

Its server answers every POST with JADE's `200 OK` (no Content-Length, `<html>` body, kept alive).
A `request` whose content holds "ping" to `ping@NAME` gets `inform "pong"`, as JADE's PingAgent
answers; a request to `df@NAME` gets JADE's DF `inform` with the search result. Replies go to the
sender's `:addresses` as JADE sends them: absolute-form target, `Connection: Keep-Alive`, CRLF
beyond Content-Length, the answer read line by line up to the blank line, never a body."""
import re
import socket
import threading

ANSWER = (b"HTTP/1.1 200 OK\r\nContent-Type: text/html\r\nCache-Control: no-cache\r\n"
          b"Connection: Keep-Alive\r\n\r\n<html><body><h1>200 OK</h1></body></html>\r\n")


def _read_line(sock, buf):
    while b"\r\n" not in buf[0]:
        chunk = sock.recv(65536)
        if not chunk:
            return None
        buf[0] += chunk
    line, buf[0] = buf[0].split(b"\r\n", 1)
    return line


def _read_exact(sock, buf, n):
    while len(buf[0]) < n:
        chunk = sock.recv(65536)
        if not chunk:
            return None
        buf[0] += chunk
    data, buf[0] = buf[0][:n], buf[0][n:]
    return data


def acl_of(body):
    """The ACL part of a multipart/mixed MTP body."""
    start = body.index(b"Content-Type: application/text")
    start = body.index(b"\r\n\r\n", start) + 4
    end = body.rindex(b"\r\n--")
    return body[start:end].decode("utf-8")


class JadeLikePlatform:
    def __init__(self, name="jadeplat"):
        self.name = name
        self.listener = socket.socket()
        self.listener.bind(("127.0.0.1", 0))
        self.listener.listen(16)
        self.port = self.listener.getsockname()[1]
        self.url = f"http://127.0.0.1:{self.port}/acc"
        self.received = []          # ACL texts received
        self.request_lines = []     # request lines received
        self.replies_answered = []  # status lines our replies got
        self._threads = []
        self._stop = False
        t = threading.Thread(target=self._accept, daemon=True)
        t.start()

    def close(self):
        """Stops listening (the blocked accept wakes on the shutdown)."""
        self._stop = True
        try:
            self.listener.shutdown(socket.SHUT_RDWR)
        except OSError:
            pass
        self.listener.close()

    def _accept(self):
        while not self._stop:
            try:
                conn, _ = self.listener.accept()
            except OSError:
                return
            t = threading.Thread(target=self._serve, args=(conn,), daemon=True)
            t.start()

    def _serve(self, conn):
        buf = [b""]
        with conn:
            while True:
                line = _read_line(conn, buf)
                while line == b"":  # The CRLF a JADE-like writer leaves beyond a body.
                    line = _read_line(conn, buf)
                if line is None:
                    return
                self.request_lines.append(line.decode())
                headers = {}
                while True:
                    h = _read_line(conn, buf)
                    if h is None:
                        return
                    if h == b"":
                        break
                    k, _, v = h.decode().partition(":")
                    headers[k.strip().lower()] = v.strip()
                body = _read_exact(conn, buf, int(headers.get("content-length", "0")))
                if body is None:
                    return
                conn.sendall(ANSWER)
                acl = acl_of(body)
                self.received.append(acl)
                threading.Thread(target=self._act, args=(acl,), daemon=True).start()

    def _act(self, acl):
        receiver = re.search(r":receiver\s*\(set\s*\(\s*agent-identifier\s+:name\s+(\S+)", acl)
        sender = re.search(r":sender\s*\(\s*agent-identifier\s+:name\s+(\S+)\s+:addresses\s*\(sequence\s+(\S+?)\s*\)", acl)
        if not receiver or not sender or not re.match(r"\(request", acl, re.I):
            return
        field = lambda name: (re.search(r":" + name + r"\s+(\S+?)[\s)]", acl) or [None, None])[1]
        me = receiver.group(1)
        content = re.search(r':content\s+"((?:[^"\\]|\\.)*)"', acl)
        if me == f"ping@{self.name}" and content and "ping" in content.group(1):
            answer = '"pong"'
        elif me == f"df@{self.name}":
            answer = '"((result (action (agent-identifier :name df@%s) (search (df-agent-description) ' \
                     '(search-constraints :max-results -1))) (sequence (df-agent-description :name ' \
                     '(agent-identifier :name ping@%s) :services (set (service-description :name ' \
                     'ping@%s :type PingAgent :ownership TILAB))))))"' % ((self.name,) * 3)
        else:
            return
        reply = (f"(INFORM\n :sender  ( agent-identifier :name {me}  :addresses (sequence {self.url} ))\n"
                 f" :receiver  (set ( agent-identifier :name {sender.group(1)}  :addresses (sequence {sender.group(2)} )) )\n"
                 f" :content  {answer} \n"
                 f" :in-reply-to  {field('reply-with')}  :conversation-id  {field('conversation-id')} )")
        self._post(sender.group(2), sender.group(1), reply)

    def _post(self, url, to, acl):
        m = re.match(r"http://([^:/]+):(\d+)(/\S*)", url)
        host, port = m.group(1), int(m.group(2))
        boundary = "6a7132af4a458452a5076f359c7dce4"
        payload = acl.encode()
        envelope = (f'<?xml version="1.0"?>\n<envelope><params index="1"><to><agent-identifier><name>{to}</name>'
                    f"<addresses><url>{url}</url></addresses></agent-identifier></to><from><agent-identifier>"
                    f"<name>ping@{self.name}</name><addresses><url>{self.url}</url></addresses></agent-identifier>"
                    f"</from><acl-representation>fipa.acl.rep.string.std</acl-representation><payload-length>"
                    f"{len(payload)}</payload-length><date>20261215Z205448127</date><intended-receiver>"
                    f"<agent-identifier><name>{to}</name><addresses><url>{url}</url></addresses></agent-identifier>"
                    f"</intended-receiver></params></envelope>").encode()
        body = (b"This is not part of the MIME multipart encoded message.\r\n--" + boundary.encode() +
                b"\r\nContent-Type: application/xml\r\n\r\n" + envelope + b"\r\n--" + boundary.encode() +
                b"\r\nContent-Type: application/text\r\n\r\n" + payload + b"\r\n--" + boundary.encode() + b"--\r\n")
        head = (f"POST {url} HTTP/1.1\r\nCache-Control: no-cache\r\nMime-Version: 1.0\r\nHost: {host}:{port}\r\n"
                f'Content-Type: multipart/mixed ; boundary="{boundary}"\r\nContent-Length: {len(body)}\r\n'
                f"Connection: Keep-Alive\r\n\r\n").encode()
        with socket.create_connection((host, port), timeout=10) as s:
            s.sendall(head + body + b"\r\n")
            buf = [b""]
            line = _read_line(s, buf)
            while line is not None and not line.startswith(b"HTTP/1."):
                line = _read_line(s, buf)
            self.replies_answered.append(line.decode() if line else None)
