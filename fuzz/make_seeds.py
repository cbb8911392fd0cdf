#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets (fuzz/corpora/<target>/) from real bytes in data/:
JADE's HTTP MTP request as it went over the wire, the Sphero SDK's packets, camera datagrams in
both formats (signed with the camera fuzz target's key too). The policy seeds are files coral
itself wrote (fuzz/README.md says how); this script leaves them alone. Run from anywhere."""
import hashlib
import hmac
import json
import pathlib
import socket
import struct
import subprocess

root = pathlib.Path(__file__).resolve().parent.parent
corpora = root / "fuzz" / "corpora"
FUZZ_CAMERA_KEY = b"coral fuzz camera key, 32 bytes"  # camera_frame_fuzz.cc's


def write(target, name, data):
    folder = corpora / target
    folder.mkdir(parents=True, exist_ok=True)
    (folder / name).write_bytes(data)


def crlf(text):
    return text.replace("\n", "\r\n")


def jade_request():
    """data/jade_http_mtp_inform.txt as JADE sent it (transport/testing/jade_peer.cc's rule)."""
    text = (root / "data" / "jade_http_mtp_inform.txt").read_text()
    head, body = text.split("\n\n", 1)
    content_type = next(l for l in head.split("\n") if l.startswith("Content-Type"))
    boundary = "--" + content_type[content_type.index('"') + 1:content_type.rindex('"')]
    xml = body.index("<?xml")
    xml_end = body.index("\n" + boundary, xml)
    marker = "Content-Type: application/text\n\n"
    acl = body.index(marker, xml_end) + len(marker)
    acl_end = body.index("\n" + boundary + "--")
    wire_body = (crlf(body[:xml]) + body[xml:xml_end] + crlf(body[xml_end:acl]) +
                 body[acl:acl_end] + crlf(body[acl_end:]))
    return crlf(head) + "\r\n\r\n" + wire_body, wire_body


def http_seeds():
    request, body = jade_request()
    # The first byte of an input is the fuzz target's: how the stream is cut, which limits.
    write("http_mtp_request_fuzz", "jade_inform", b"\x07" + request.encode())
    write("http_mtp_request_fuzz", "jade_inform_bytewise", b"\x00" + request.encode())
    write("http_mtp_request_fuzz", "jade_inform_small_limits", b"\x4f" + request.encode())
    write("http_mtp_request_fuzz", "jade_inform_then_crlf_pipelined",
          b"\x3f" + (request + "\r\n" + request).encode())
    origin = request.replace("POST http://127.0.0.1:9000/acc HTTP/1.1", "POST /acc HTTP/1.1", 1)
    write("http_mtp_request_fuzz", "origin_form_expect_continue",
          b"\x10" + origin.replace("\r\n\r\n", "\r\nExpect: 100-continue\r\n\r\n", 1).encode())
    write("http_mtp_request_fuzz", "get_with_query",
          b"\x05GET /api/messages?agent=a%40b&limit=10 HTTP/1.0\r\nHost: x\r\n\r\n")


def camera_binary(sequence, robots, key=None):
    flags = 1 if key else 0
    out = b"CRCM" + struct.pack(">BBHIq", 1, flags, len(robots), sequence, 1_000_000_000)
    for rid, status, x, y, heading, sigma in robots:
        out += struct.pack(">HBBffff", rid, status, 0, x, y, heading, sigma)
    if key:
        out += hmac.new(key, out, hashlib.sha256).digest()
    return out


def camera_seeds():
    two = [(0, 0, 100.25, 300.5, 90.0, 1.5), (1, 1, 0.0, 0.0, 0.0, 0.0)]
    write("camera_frame_fuzz", "legacy", b"G:0100,0300 R:eeee,eeee")
    write("camera_frame_fuzz", "legacy_thesis", b"G:0412,0398 R:0151,0222")
    write("camera_frame_fuzz", "binary_two", camera_binary(5, two))
    write("camera_frame_fuzz", "binary_empty", camera_binary(1, []))
    write("camera_frame_fuzz", "binary_two_signed", camera_binary(6, two, FUZZ_CAMERA_KEY))
    many = [(i, 0, 10.0 * i, 5.0 * i, 3.0 * i, 0.5) for i in range(8)]
    write("camera_frame_fuzz", "binary_eight_signed", camera_binary(7, many, FUZZ_CAMERA_KEY))


def sphero_seeds():
    golden = json.loads((root / "data" / "sphero_golden.json").read_text())
    n = 0
    for group in ("responses", "vectors"):
        for entry in golden.get(group, []):
            packet = bytes.fromhex(entry["packet"].replace(" ", ""))
            write("sphero_response_fuzz", f"{group}_{n:02d}", packet)
            n += 1


def client_hello(*options):
    """The first record `openssl s_client OPTIONS` sends to a listener: its ClientHello."""
    with socket.socket() as listener:
        listener.bind(("127.0.0.1", 0))
        listener.listen(1)
        client = subprocess.Popen(["openssl", "s_client", "-connect",
                                   f"127.0.0.1:{listener.getsockname()[1]}", *options],
                                  stdin=subprocess.PIPE, stdout=subprocess.DEVNULL,
                                  stderr=subprocess.DEVNULL)
        connection, _ = listener.accept()
        connection.settimeout(5)
        data = b""
        while len(data) < 5 or len(data) < 5 + int.from_bytes(data[3:5], "big"):
            chunk = connection.recv(65536)
            if not chunk:
                break
            data += chunk
        connection.close()
        client.kill()
        client.wait()
        return data


def tls_seeds():
    # The first byte cuts the stream in pieces of 8k+1 bytes: 0x7f whole, 0x02 17 at a time.
    for name, options in (("tls13", ["-tls1_3", "-servername", "localhost"]),
                          ("tls12", ["-tls1_2"]), ("any", [])):
        hello = client_hello(*options)
        write("tls_handshake_fuzz", f"client_hello_{name}", b"\x7f" + hello)
        write("tls_handshake_fuzz", f"client_hello_{name}_in_pieces", b"\x02" + hello)
    write("tls_handshake_fuzz", "plain_http", b"\x7fGET / HTTP/1.1\r\nHost: x\r\n\r\n")
    write("tls_handshake_fuzz", "truncated_record", b"\x00\x16\x03\x01\x02\x00\x01\x00\x01\xfc\x03\x03")


http_seeds()
camera_seeds()
sphero_seeds()
tls_seeds()
for folder in sorted(corpora.iterdir()):
    print(folder.relative_to(root), len(list(folder.iterdir())), "seeds")
