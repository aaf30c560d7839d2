#!/usr/bin/env python3
"""bench/big_mesh.py N OUT.obj - a closed bumpy torus of about N triangles as an OBJ, for measuring
loading and meshc on huge files (docs/simulator.md). Deterministic: the same N gives the same file."""
import math
import sys


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: big_mesh.py TRIANGLES OUT.obj")
    triangles = int(sys.argv[1])
    u = max(3, int(math.sqrt(triangles / 2)))
    v = max(3, triangles // (2 * u))
    with open(sys.argv[2], "w") as f:
        f.write(f"# bumpy torus, {u} x {v} quads, {2 * u * v} triangles (bench/big_mesh.py)\n")
        for i in range(u):
            a = 2 * math.pi * i / u
            for j in range(v):
                b = 2 * math.pi * j / v
                r = 0.35 + 0.02 * math.sin(7 * a) * math.sin(5 * b)
                x = (1 + r * math.cos(b)) * math.cos(a)
                y = (1 + r * math.cos(b)) * math.sin(a)
                z = r * math.sin(b)
                f.write(f"v {x:.6f} {y:.6f} {z:.6f}\n")
        for i in range(u):
            for j in range(v):
                p = i * v + j + 1
                q = ((i + 1) % u) * v + j + 1
                pn = i * v + (j + 1) % v + 1
                qn = ((i + 1) % u) * v + (j + 1) % v + 1
                f.write(f"f {p} {q} {qn}\nf {p} {qn} {pn}\n")


if __name__ == "__main__":
    main()
