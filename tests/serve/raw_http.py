"""raw_http.py: requests to `bikedesign serve` written byte for byte, as
curl cannot send them (tests/cli/test_serve.sh, python3's standard
library only).

    raw_http.py send HOST PORT FILE     sends FILE as it is, then prints
                                        the answer (status line, headers,
                                        body) until the server closes
                                        (at most 10 s)
    raw_http.py shapes HOST PORT FILE...
                                        sends each FILE in turn (one
                                        connection each) and prints a line
                                        "FILE: SHAPE" for each answer (see
                                        shape())
    raw_http.py abort HOST PORT N [mixed]
                                        N uploads of JSON that announce a
                                        body of 2000 bytes and close the
                                        socket after 0, 10 or 1000 of
                                        them; mixed: JSON or not, a
                                        foreign Origin or none
    raw_http.py slow HOST PORT N        N clients send the head of a GET
                                        in three parts 0.3 s apart (one
                                        a byte at a time), and while they
                                        are at it another asks at once;
                                        prints "fast: STATUS" and "slow:
                                        K of N answered 200"
    raw_http.py pipeline HOST PORT N    N GET requests in one write on
                                        one connection; prints "K of N
                                        answered 200"
    raw_http.py flood HOST PORT PID N   N connections held open, sending
                                        nothing, for 2 s (more than a
                                        server under a low ulimit -n has
                                        descriptors for); prints "cpu: S
                                        s in 2 s" (the server's, PID,
                                        from /proc/PID/stat: user and
                                        system), closes them, then one
                                        GET: "after: STATUS"
"""

import json
import os
import re
import socket
import sys
import time


def drain(s, done=None):
    """What s receives until the server closes it (or resets it, or done
    says the bytes so far are enough), and whether it closed: False when
    the socket's timeout ran out first."""
    out = b""
    while done is None or not done(out):
        try:
            d = s.recv(65536)
        except socket.timeout:
            return out, False
        except OSError:  # reset by the server
            break
        if not d:
            break
        out += d
    return out, True


def send(host, port, data, timeout=10.0):
    """The answer, and whether the server closed the connection after it
    (within timeout seconds)."""
    s = socket.create_connection((host, port), timeout=timeout)
    try:
        s.sendall(data)
        return drain(s)
    finally:
        s.close()


def shape(out, closed):
    """The answer in words: "STATUS BODY", BODY json (an object of
    exactly "error" and "status", the status the status line's), html
    (libmicrohttpd's own pages) or other; then "twice" when the header
    comes twice (libmicrohttpd 0.9.75's answers to some requests: the
    first header's Content-Length counts the second header and the start
    of the body), "then N more bytes" for anything past the body its
    Content-Length announces, "not closed" when the server kept the
    connection open (10 s).  "no answer" for none.  A JSON answer's
    error message follows after " | "."""
    if not out:
        return "no answer" + ("" if closed else ", not closed")
    end = out.find(b"\r\n\r\n")
    if not out.startswith(b"HTTP/1.1 ") or end < 0:
        return "not HTTP: %r" % out[:40]
    head, rest = out[:end], out[end + 4:]
    status = head.split(b" ")[1].decode("ascii", "replace")
    m = re.search(rb"\r\ncontent-length: *([0-9]+)", head, re.I)
    n = int(m.group(1)) if m else len(rest)
    twice = rest.startswith(head + b"\r\n\r\n")
    if twice:
        rest = rest[end + 4:]
    body, more = rest[:n], rest[n:]
    msg = ""
    try:
        b = json.loads(body.decode("utf-8"))
        kind = "json" if (isinstance(b, dict) and
                          sorted(b) == ["error", "status"] and
                          str(b["status"]) == status) else "other"
        if kind == "json":
            msg = " | " + b["error"]
    except ValueError:
        kind = "html" if body.startswith(b"<html>") else "other"
    words = [status, kind]
    if twice:
        words.append("twice")
    if more:
        words.append("then %d more bytes" % len(more))
    if not closed:
        words.append("not closed")
    return " ".join(words) + msg


def abort(host, port, n, mixed):
    hostport = "%s:%d" % (host, port)
    for i in range(n):
        body = b"x" * (0, 10, 1000)[i % 3]
        ctype = ("application/json", "text/plain")[(i // 3) % 2 * mixed]
        origin = ("", "Origin: http://attacker.example\r\n")[
            (i // 6) % 2 * mixed]
        head = ("POST /api/eig HTTP/1.1\r\nHost: %s\r\nContent-Type: %s\r\n"
                "%sContent-Length: 2000\r\n\r\n" % (hostport, ctype, origin))
        s = socket.create_connection((host, port), timeout=10.0)
        s.sendall(head.encode() + body)
        s.close()


def get_head(host, port):
    return ("GET /api/params HTTP/1.1\r\nHost: %s:%d\r\n"
            "Connection: close\r\n\r\n" % (host, port)).encode()


def status_of(out):
    m = re.match(rb"HTTP/1.1 ([0-9]+) ", out)
    return m.group(1).decode() if m else "none"


def slow(host, port, n):
    head = get_head(host, port)
    cut = (len(head) // 3, 2 * len(head) // 3)
    socks = [socket.create_connection((host, port), timeout=10.0)
             for _ in range(n)]
    for s in socks:
        s.sendall(head[:cut[0]])
    time.sleep(0.3)
    print("fast: %s" % status_of(send(host, port, head, 5.0)[0]))
    for i, s in enumerate(socks):
        if i == 0:
            for b in head[cut[0]:cut[1]]:
                s.sendall(bytes([b]))
                time.sleep(0.002)
        else:
            s.sendall(head[cut[0]:cut[1]])
    time.sleep(0.3)
    good = 0
    for s in socks:
        s.sendall(head[cut[1]:])
    for s in socks:
        out = drain(s)[0]
        s.close()
        good += status_of(out) == "200"
    print("slow: %d of %d answered 200" % (good, n))


def pipeline(host, port, n):
    one = ("GET /api/params HTTP/1.1\r\nHost: %s:%d\r\n\r\n"
           % (host, port)).encode()
    s = socket.create_connection((host, port), timeout=10.0)
    s.sendall(one * n)
    want = b"HTTP/1.1 200 OK\r\n"
    out = drain(s, lambda got: got.count(want) >= n)[0]
    s.close()
    print("%d of %d answered 200" % (out.count(want), n))


def cpu_seconds(pid):
    """The user and system CPU time of process pid [s] (proc(5): fields
    14 and 15 of /proc/PID/stat, after the command's parentheses)."""
    with open("/proc/%d/stat" % pid) as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def flood(host, port, pid, n):
    socks = [socket.create_connection((host, port), timeout=10.0)
             for _ in range(n)]
    time.sleep(0.2)  # the server has taken what it can
    c0 = cpu_seconds(pid)
    time.sleep(2.0)
    print("cpu: %.2f s in 2 s" % (cpu_seconds(pid) - c0))
    for s in socks:
        s.close()
    time.sleep(0.3)
    print("after: %s" % status_of(send(host, port, get_head(host, port),
                                       5.0)[0]))


def main():
    cmd, host, port = sys.argv[1], sys.argv[2], int(sys.argv[3])
    if cmd == "send":
        with open(sys.argv[4], "rb") as f:
            sys.stdout.buffer.write(send(host, port, f.read())[0])
    elif cmd == "shapes":
        for name in sys.argv[4:]:
            with open(name, "rb") as f:
                print("%s: %s" % (name, shape(*send(host, port, f.read()))))
    elif cmd == "abort":
        abort(host, port, int(sys.argv[4]),
              int(len(sys.argv) > 5 and sys.argv[5] == "mixed"))
    elif cmd == "slow":
        slow(host, port, int(sys.argv[4]))
    elif cmd == "pipeline":
        pipeline(host, port, int(sys.argv[4]))
    elif cmd == "flood":
        flood(host, port, int(sys.argv[4]), int(sys.argv[5]))
    else:
        sys.exit("raw_http.py: unknown command " + cmd)


if __name__ == "__main__":
    main()
