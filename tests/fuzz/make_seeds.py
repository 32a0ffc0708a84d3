#!/usr/bin/env python3
"""Writes the seed corpus under tests/fuzz/corpus/<target>/ (small, hand-picked inputs in each
harness's input layout; see the comment at the top of each fuzz_*.cpp). Files found by fuzzing
and kept as regressions live beside them as crash-* / regress-* and are not touched."""
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def write(target, name, data):
    d = os.path.join(HERE, "corpus", target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "seed-" + name), "wb") as f:
        f.write(data)


TEXT = {
    "csv": b"t,qw,qx,qy,qz\n0,1,0,0,0\n1,0.5,0.5,0.5,0.5\n",
    "euroc": b"#timestamp,p_x,p_y,p_z,q_w,q_x,q_y,q_z\n1403636579758555392,4.6,-1.8,0.78,0.53,-0.15,-0.82,-0.22\n",
    "tum": b"# ground truth\n# timestamp tx ty tz qx qy qz qw\n1305031102.1758 1.3405 0.6266 1.6575 0.6574 0.6126 -0.2949 -0.3248\n",
    "tsv": b"a\tb\tc\n1\t2\t3\n\n# note\n4\t5\t6\n",
    "semicolon": b"x;y;z\r\n1,5;2;3\r\n",
    "quoted": b'name,"a,b",c\n"1,2",3,4\n',
    "bom_crlf": b"\xef\xbb\xbft,w,x,y,z\r\n0,1,0,0,0\r\n1,1,0,0,0",
    "ragged": b"1,2,3\n1,2\n1,2,3,4,5\n,,\n",
    "binary": b"1,2,3\n\x00\xff\xfe\n4,5,6\n",
    "specials": b"nan,inf,-inf,1e400,-0,+1\n",
    "blank_first": b"\n\n  \n1 2 3\n",
}
FORMATS = {"auto": 0, "csv": 1, "semicolon": 2, "tsv": 3, "ssv": 4, "json": 5, "jsonl": 6}
JSON = {
    "doc_arrays": b"[[0,1,0,0,0],[1,0.5,0.5,0.5,0.5]]",
    "doc_objects": b'[\n {"t": 0, "qw": 1, "qx": 0, "qy": 0, "qz": 0},\n {"qx": 0, "t": 1, "qw": 1, "qy": 0, "qz": 0}\n]\n',
    "doc_nested": b'[[1, "a\\"]", {"k": [1, {"x": null}]}, true, false, null, -1.5e-3]]',
    "doc_empty": b"[]",
    "doc_truncated": b"[[1,2],[3,",
    "doc_trailing": b"[[1]] x",
    "lines": b'{"t":0,"q":[1,0,0,0]}\n\n{"t":1,"q":[1,0,0,0]}\n',
    "lines_arrays": b"[0,1,0,0,0]\n[1,1,0,0,0]\r\n",
    "lines_bad": b'{"a":1}\n{"b":1}\n{"a":1,"a":2}\n{"a":}\n[1]\n',
    "missing_key": b'[{"a":1,"b":2},{"a":3}]',
    "unicode": '[["\u00e9\u4e2d\U0001f600", 1]]'.encode(),
}

for name, text in TEXT.items():
    for fmt in ("auto", "csv", "ssv"):
        write("fuzz_records", f"{name}-{fmt}", bytes([FORMATS[fmt], 0, 0]) + text)
    write("fuzz_records", f"{name}-h1-chunk3", bytes([0, 2, 3]) + text)
write("fuzz_records", "tsv-tsv", bytes([3, 0, 0]) + TEXT["tsv"])
write("fuzz_records", "semicolon-semicolon", bytes([2, 1, 5]) + TEXT["semicolon"])
for name, text in JSON.items():
    write("fuzz_records", f"{name}-auto", bytes([0, 0, 0]) + text)
    for mode, b in (("json", 0), ("jsonl", 1), ("auto", 2)):
        write("fuzz_json", f"{name}-{mode}", bytes([b, 0]) + text)
    write("fuzz_json", f"{name}-json-chunk2", bytes([0, 2]) + text)

REPS = ["quat", "quat:xyzw", "quat:jpl", "quat:jpl:wxyz", "matrix:col", "transform",
        "transform:3x4", "pose:xyzw", "rotvec:deg", "axis-angle", "euler:ZYX:deg",
        "euler:zxz:passive", "euler:sxyz", "mrp:inv", "quat:bogus", "euler:XX", "euler",
        "matrix:deg:rad", "rotvec:deg:deg"]
for i, rep in enumerate(REPS):
    r = rep.encode()
    nums = struct.pack("<16d", *[0.5, -0.5, 0.5, 0.5, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1])
    write("fuzz_representation", f"{i:02d}", bytes([len(r)]) + r + bytes([0]) + nums)

LITERALS = [b"1,0,0,0", b"quat=0.5,0.5,0.5,0.5", b"euler:ZYX:deg=90,0,0", b"90 0 0",
            b"-0.5,0.5,0.5,0.5", b"quat:inv=1 2 3 4", b"matrix=1,0,0,0,1,0,0,0,1",
            b"matrix=1,0,0,0,1,0,0,0,-1", b"quat=0,0,0,0", b"quat=nan,0,0,0", b"quat=1,0,0",
            b"euler:ZYX=abc,0,0", b"eulr:ZYX=1,2,3", b"=1,2,3", b"axis-angle=0,0,0,1",
            b"rotvec:deg=180,0,0", b"pose=1,2,3,1,0,0,0", b"transform=1,0,0,1,0,1,0,2,0,0,1,3"]
for i, lit in enumerate(LITERALS):
    write("fuzz_literal", f"{i:02d}", bytes([i * 7 % 60, i % 4]) + lit)

for i in range(24):
    mode = i % 3
    if mode == 0:
        nums = struct.pack("<16d", *[(-1) ** k * (k + 1) / 7 for k in range(16)])
    elif mode == 1:
        nums = bytes((k * 37 + i) % 256 for k in range(32))
    else:
        nums = bytes((k * 5 + i) % 256 for k in range(32))
    write("fuzz_roundtrip", f"{i:02d}", bytes([i * 11 % 256, mode]) + nums)
