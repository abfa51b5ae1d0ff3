#!/usr/bin/env python3
"""Writes the big inputs of BENCHMARKS.md's "10 million points" section (binary PCD, float x y z).

  make_big_cloud.py cylinder N out.pcd   # 80 % on 270 deg of a tilted cylinder (r 50, noise 0.05), 20 % clutter
  make_big_cloud.py seam N out.pcd       # a dense noisy wave seam around a cylinder (r 50, noise 0.02)
"""
import array, math, random, sys

def main():
    kind, n, path = sys.argv[1], int(sys.argv[2]), sys.argv[3]
    rnd = random.Random(7)
    xyz = array.array('f', bytes(12 * n))
    d = (0.3420201, 0.0, 0.9396926)  # 20 deg tilt
    e1 = (0.9396926, 0.0, -0.3420201)
    e2 = (0.0, 1.0, 0.0)
    for i in range(n):
        if kind == 'cylinder':
            if i % 5 == 4:
                p = (rnd.uniform(-80, 80), rnd.uniform(-80, 80), rnd.uniform(-20, 170))
            else:
                a, h, r = rnd.uniform(0, 1.5 * math.pi), rnd.uniform(0, 150), 50 + rnd.gauss(0, 0.05)
                c, s = r * math.cos(a), r * math.sin(a)
                p = (10 + h * d[0] + c * e1[0] + s * e2[0], h * d[1] + c * e1[1] + s * e2[1], h * d[2] + c * e1[2] + s * e2[2])
        else:
            a = 2 * math.pi * i / n
            p = (50 * math.cos(a) + rnd.gauss(0, 0.02), 50 * math.sin(a) + rnd.gauss(0, 0.02),
                 15 * math.sin(2 * a) + rnd.gauss(0, 0.02))
        xyz[3 * i:3 * i + 3] = array.array('f', p)
    with open(path, 'wb') as out:
        out.write(('# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH %d\nHEIGHT 1\n'
                   'VIEWPOINT 0 0 0 1 0 0 0\nPOINTS %d\nDATA binary\n' % (n, n)).encode())
        xyz.tofile(out)

if __name__ == '__main__':
    main()
