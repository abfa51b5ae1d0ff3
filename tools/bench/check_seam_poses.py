#!/usr/bin/env python3
"""Checks a pose CSV planned on `make_big_cloud.py seam` against the analytic seam (50 cos a, 50 sin a, 15 sin 2a):
distance of each pose to the nearest point of the true curve, angle of k to the true tangent (either direction),
angle of b to the radial direction from the z axis. BENCHMARKS.md's issue-7 section quotes its output.

  check_seam_poses.py seam_poses.csv
"""
import csv, math, sys

def point(a): return (50 * math.cos(a), 50 * math.sin(a), 15 * math.sin(2 * a))

def tangent(a):
    t = (-50 * math.sin(a), 50 * math.cos(a), 30 * math.cos(2 * a))
    n = math.sqrt(sum(x * x for x in t))
    return tuple(x / n for x in t)

def angle(u, v): return math.degrees(math.acos(max(-1.0, min(1.0, sum(x * y for x, y in zip(u, v))))))

def main():
    distances, tangents, normals = [], [], []
    for r in csv.DictReader(open(sys.argv[1])):
        p = (float(r['x']), float(r['y']), float(r['z']))
        a = math.atan2(p[1], p[0])
        for step in (1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7):  # refine the nearest parameter
            for _ in range(20):
                a = min((a - step, a, a + step), key=lambda s: sum((q - c) ** 2 for q, c in zip(point(s), p)))
        distances.append(math.sqrt(sum((q - c) ** 2 for q, c in zip(point(a), p))))
        k = (float(r['kx']), float(r['ky']), float(r['kz']))
        tangents.append(min(angle(k, tangent(a)), 180 - angle(k, tangent(a))))
        normals.append(angle((float(r['bx']), float(r['by']), float(r['bz'])), (math.cos(a), math.sin(a), 0.0)))
    for name, v in (('distance', distances), ('k vs tangent deg', tangents), ('b vs radial deg', normals)):
        v.sort()
        print('%s: median %.4f max %.4f' % (name, v[len(v) // 2], v[-1]))
    print('poses: %d' % len(distances))

if __name__ == '__main__':
    main()
