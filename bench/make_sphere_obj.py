#!/usr/bin/env python3
"""Writes the benchmark sphere of about N triangles as OBJ: the mesh of src/geometry/uv_sphere.cpp."""
import math
import sys


def sphere_obj(triangles: int, path: str) -> None:
    # 2 * slices * (stacks - 1) triangles, slices = 2 * (stacks - 1)
    rings = max(2, round(math.sqrt(triangles / 4)))  # stacks - 1
    slices = max(3, triangles // (2 * rings))
    stacks = rings + 1
    with open(path, "w", buffering=1 << 20) as out:
        out.write(f"# UV sphere, {2 * slices * rings} triangles\n")
        out.write("v 0 1 0\n")
        for i in range(1, stacks):
            th = math.pi * i / stacks
            y, r = math.cos(th), math.sin(th)
            out.write("".join(f"v {r * math.cos(2 * math.pi * j / slices):.6f} {y:.6f} "
                              f"{-r * math.sin(2 * math.pi * j / slices):.6f}\n" for j in range(slices)))
        out.write("v 0 -1 0\n")
        last = 2 + slices * (stacks - 1)  # 1-based index of the south pole

        def v(i, j):  # ring i in 1..stacks-1, column j
            return 2 + (i - 1) * slices + (j % slices)

        lines = [f"f 1 {v(1, j)} {v(1, j + 1)}\n" for j in range(slices)]
        for i in range(1, stacks - 1):
            for j in range(slices):
                a, b, c, d = v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1)
                lines.append(f"f {a} {b} {c}\nf {a} {c} {d}\n")
        lines += [f"f {v(stacks - 1, j)} {last} {v(stacks - 1, j + 1)}\n" for j in range(slices)]
        out.write("".join(lines))


if __name__ == "__main__":
    sphere_obj(int(sys.argv[1]), sys.argv[2])
