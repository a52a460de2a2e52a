#!/usr/bin/python3
"""Compares the two codes' states after the same prescribed steps (bench/peers/yade/README.md).

  compare_steps.py OURS_DIR YADE_DIR PACKING_DIR [--tol 1e-2]

OURS_DIR holds contacts.STEP.txt and spheres.STEP.txt of in.prescribed_steps, YADE_DIR the
contacts.STEP.csv and spheres.STEP.csv of prescribed_steps.py (written after steps k and
k + 1), both started from the grains of PACKING_DIR. The two integrators sample the
same trajectory at different moments, so each quantity of our step k is compared with
YADE's at the moment it describes:
* positions after k moves (unwrapped in both): YADE after step k;
* the contacts our dump re-evaluates on those positions (overlaps, normal forces, and the
  tangential springs after k increments): YADE computes them in its step k + 1;
* our full-step velocities v_k: the mean of YADE's half-step v_(k-1/2) and v_(k+1/2),
  after its steps k and k + 1.
What is left by this alignment is measured: about 1e-3 (prescribed_steps.py's start-up
gives YADE's first spring increment a velocity of -F dt / 2m, and a clump's sphere
velocities are averaged over half steps), hence the default --tol 1e-2.

Per step: the contacts found by one code only; the largest difference over matched
contacts of the normal force, the tangential force (both relative to the mean normal
force) and the overlap (relative to the mean overlap); of the spheres' positions
(relative to the mean overlap), velocities and angular velocities (relative to their
root mean squares); and each code's Love-Weber stress with
branch vectors between body centres (sxx, syy, q/p). Then the first step and quantity
whose difference exceeds --tol.
"""
import argparse
import csv
import glob
import json
import math
import os
import re


def read_lammps_dump(path, item):
    with open(path) as f:
        lines = f.read().splitlines()
    start = lines.index(next(l for l in lines if l.startswith('ITEM: ' + item))) + 1
    return [l.split() for l in lines[start:]]


def read_ours(d, step):
    rows = read_lammps_dump(os.path.join(d, 'contacts.%d.txt' % step), 'ENTRIES')
    contacts = {}
    for t in rows:
        p, q = int(float(t[0])), int(float(t[1]))
        # compute pair/gran/local gives the force on the first atom: the force on the higher tag
        s = -1.0 if p < q else 1.0
        contacts[(min(p, q), max(p, q))] = (s * float(t[2]), s * float(t[3]), s * float(t[4]), s * float(t[5]), float(t[6]))
    rows = read_lammps_dump(os.path.join(d, 'spheres.%d.txt' % step), 'ATOMS')
    spheres = {int(t[0]): tuple(float(x) for x in t[1:6]) for t in rows}
    return contacts, spheres


def read_yade(d, step):
    contacts, spheres = {}, {}
    with open(os.path.join(d, 'contacts.%d.csv' % step)) as f:
        lines = f.read().splitlines()
        box = tuple(float(re.search(k + r'=(\S+)', lines[0]).group(1)) for k in ('lx', 'ly'))
        for t in (l.split(',') for l in lines[2:]):
            contacts[(int(t[0]), int(t[1]))] = tuple(float(x) for x in t[4:9])
    with open(os.path.join(d, 'spheres.%d.csv' % step)) as f:
        for t in (l.split(',') for l in f.read().splitlines()[2:]):
            spheres[int(t[0])] = tuple(float(x) for x in t[1:6])
    return contacts, spheres, box


class Bodies:
    """Sphere tag -> grain, and the grains' centres recovered from two of their spheres."""

    def __init__(self, folder):
        meta = json.load(open(os.path.join(folder, 'packing.json')))
        self.thickness = float(meta.get('thickness', 1.0))
        self.grain_of, self.start, members = {}, {}, {}
        for k, r in enumerate(csv.DictReader(open(os.path.join(folder, 'circles.csv')))):
            g = int(float(r['id']))
            self.grain_of[k + 1] = g
            self.start[k + 1] = (float(r['x']), float(r['y']))
            members.setdefault(g, []).append(k + 1)
        self.members = members
        self.centre0 = {int(float(r['id'])): (float(r['x']), float(r['y'])) for r in csv.DictReader(open(os.path.join(folder, 'grains.csv')))}

    def centres(self, spheres):
        out = {}
        for g, tags in self.members.items():
            a = tags[0]
            arm = (self.start[a][0] - self.centre0[g][0], self.start[a][1] - self.centre0[g][1])
            turn = 0.0
            if len(tags) > 1:
                b = tags[1]
                before = math.atan2(self.start[b][1] - self.start[a][1], self.start[b][0] - self.start[a][0])
                turn = math.atan2(spheres[b][1] - spheres[a][1], spheres[b][0] - spheres[a][0]) - before
            c, s = math.cos(turn), math.sin(turn)
            out[g] = (spheres[a][0] - (c * arm[0] - s * arm[1]), spheres[a][1] - (s * arm[0] + c * arm[1]))
        return out


def nearest_image(d, length):
    return d - length * round(d / length)


def love_weber(bodies, contacts, spheres, box):
    c = bodies.centres(spheres)
    sxx = syy = sxy = 0.0
    for (p, q), v in contacts.items():
        gp, gq = bodies.grain_of[p], bodies.grain_of[q]
        lx, ly = nearest_image(c[gq][0] - c[gp][0], box[0]), nearest_image(c[gq][1] - c[gp][1], box[1])
        fx, fy = v[0] + v[2], v[1] + v[3]
        sxx += fx * lx
        syy += fy * ly
        sxy += 0.5 * (fx * ly + fy * lx)
    a = box[0] * box[1] * bodies.thickness
    sxx, syy, sxy = sxx / a, syy / a, sxy / a
    p = 0.5 * (sxx + syy)
    return sxx, syy, math.hypot(0.5 * (sxx - syy), sxy) / p if p else float('nan')


def steps_in(d, pattern):
    found = (re.search(pattern, os.path.basename(p)) for p in glob.glob(os.path.join(d, '*')))
    return {int(m.group(1)) for m in found if m}


def mean(values):
    values = list(values)
    return sum(values) / len(values) if values else float('nan')


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('ours')
    ap.add_argument('yade')
    ap.add_argument('packing')
    ap.add_argument('--tol', type=float, default=1e-2)
    a = ap.parse_args()
    bodies = Bodies(a.packing)
    written = steps_in(a.yade, r'^contacts\.(\d+)\.csv$')
    steps = sorted(k for k in steps_in(a.ours, r'^contacts\.(\d+)\.txt$') if {k, k + 1} <= written)
    names = ('normal force', 'tangential force', 'overlap', 'position', 'velocity', 'angular velocity')
    print('%6s %6s %6s %4s %4s | %9s %9s %9s %9s %9s %9s | %s' %
          ('step', 'n_ours', 'n_yade', 'ours', 'yade', 'dFn', 'dFt', 'd(delta)', 'dx', 'dv', 'domega',
           'ours: sxx syy q/p | YADE: sxx syy q/p'))
    first = None
    for s in steps:
        co, so = read_ours(a.ours, s)
        cy, sy, _b = read_yade(a.yade, s + 1)  # the contacts
        _c, sp, box = read_yade(a.yade, s)  # positions; the cell (the dumps print ours to 6 digits)
        sv = {t: tuple(0.5 * (x + y) for x, y in zip(sp[t], sy[t])) for t in sp}  # velocities at full steps
        both = co.keys() & cy.keys()
        fn = mean(math.hypot(co[k][0], co[k][1]) for k in both)
        delta = mean(co[k][4] for k in both)
        # root mean squares: a few fast bodies among many at rest set the scale
        speed = math.sqrt(mean(0.5 * (so[t][2]**2 + so[t][3]**2 + sv[t][2]**2 + sv[t][3]**2) for t in so))
        spin = math.sqrt(mean(0.5 * (so[t][4]**2 + sv[t][4]**2) for t in so))
        diffs = {
            'normal force': ((math.hypot(co[k][0] - cy[k][0], co[k][1] - cy[k][1]) / fn, k) for k in both),
            'tangential force': ((math.hypot(co[k][2] - cy[k][2], co[k][3] - cy[k][3]) / fn, k) for k in both),
            'overlap': ((abs(co[k][4] - cy[k][4]) / delta, k) for k in both),
            # both unwrapped: our dump's xu, yu; YADE never wraps
            'position': ((math.hypot(so[t][0] - sp[t][0], so[t][1] - sp[t][1]) / delta, t) for t in so),
            'velocity': ((math.hypot(so[t][2] - sv[t][2], so[t][3] - sv[t][3]) / speed, t) for t in so),
            'angular velocity': ((abs(so[t][4] - sv[t][4]) / spin, t) for t in so),
        }
        worst = {n: max(diffs[n], default=(0.0, None)) for n in names}
        lw_o, lw_y = love_weber(bodies, co, so, box), love_weber(bodies, cy, sp, box)
        only_o, only_y = sorted(co.keys() - cy.keys()), sorted(cy.keys() - co.keys())
        print('%6d %6d %6d %4d %4d | %s | %.5e %.5e %.4f | %.5e %.5e %.4f' %
              ((s, len(co), len(cy), len(only_o), len(only_y), ' '.join('%9.2e' % worst[n][0] for n in names)) + lw_o + lw_y))
        if first is None and (only_o or only_y):
            first = (s, 'contact set', 'contact %s found by %s only' % ((only_o or only_y)[0], 'ours' if only_o else 'YADE'))
        if first is None:
            for n in names:
                if worst[n][0] > a.tol:
                    k = worst[n][1]
                    src = (co, cy) if n in names[:3] else (so, sp) if n == 'position' else (so, sv)
                    first = (s, n, '%s %s: ours %s, YADE %s' % ('contact' if n in names[:3] else 'sphere', k, src[0][k], src[1][k]))
                    break
    if first:
        print('first difference above %g: step %d, %s; %s' % ((a.tol,) + first))
    else:
        print('no difference above %g in %d compared steps' % (a.tol, len(steps)))


main()
