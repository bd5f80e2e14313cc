#!/usr/bin/env python3
"""Mutational fuzzing of intentd's HTTP API: valid request bodies with random byte edits,
random methods, paths and tokens, one connection each. Fails if any answer is a 5xx or the
server dies.   usage: fuzz_requests.py INTENTD [SECONDS]"""
import os
import random
import socket
import subprocess
import sys
import time

intentd = sys.argv[1]
seconds = float(sys.argv[2]) if len(sys.argv) > 2 else 5.0
env = dict(os.environ, INTENT_TOKEN="t")
p=subprocess.Popen([intentd,"--port","0"],stdout=subprocess.PIPE,stderr=subprocess.DEVNULL,env=env,text=True)
url=p.stdout.readline().strip().split("listening on ")[1]; port=int(url.rsplit(":",1)[1])
seeds=[b'{"camera":"cam-west","stamp":1,"points":[[1,2],[3,4]]}', b'{"goals":[{"id":1,"name":"a","position":[1,1],"radius":0.5},{"id":2,"position":[7,5]}]}',
       b'{"camera":"cam-east","stamp":2,"boxes":[[1,2,3,4]]}']
paths=[("POST","/v1/detections"),("PUT","/v1/goals"),("GET","/v1/agents/p1"),("GET","/v1/health"),("DELETE","/v1/goals"),("GET","/v1/stream")]
random.seed(1); codes={}
t0=time.time(); n=0
while time.time()-t0<seconds:
    body=bytearray(random.choice(seeds))
    for _ in range(random.randint(0,6)):
        op=random.random(); i=random.randrange(len(body)) if body else 0
        if op<0.3 and body: body[i]=random.randrange(256)
        elif op<0.5 and body: del body[i]
        elif op<0.7: body[i:i]=random.choice([b'[',b']',b'{',b'}',b'"',b',',b'1e308',b'-',b'null',b'\xff',b'9'*30])
        else: body[i:i]=bytes([random.randrange(256)])
    m,path=random.choice(paths)
    auth=random.choice([b"Authorization: Bearer t\r\n", b"", b"Authorization: Bearer x\r\n"])
    req=f"{m} {path} HTTP/1.1\r\nHost: x\r\nContent-Length: {len(body)}\r\nConnection: close\r\n".encode()+auth+b"\r\n"+bytes(body)
    s=socket.create_connection(("127.0.0.1",port)); s.sendall(req); r=b""
    s.settimeout(3)
    try:
        while True:
            c=s.recv(65536)
            if not c: break
            r+=c
    except Exception as e: r+=b"EXC"
    s.close(); code=r[9:12].decode(errors="replace"); codes[code]=codes.get(code,0)+1; n+=1
    if code.startswith("5") or p.poll() is not None:
        print("BAD", code, req[:300])
        break
alive = p.poll() is None
print(n, "requests", codes, "alive" if alive else "DEAD")
p.terminate(); p.wait()
sys.exit(0 if alive and not any(c.startswith("5") for c in codes) else 1)
