#!/usr/bin/python3
"""A packing folder holding only the N grains nearest the cell's centre (bench/peers/yade).

  subset_packing.py PACKING_DIR OUT_DIR N

Keeps the cell, so a consolidated state cut this way is a cluster of grains that press on
each other as they did in the whole sample, with room around it: the step-level check on
few contacts. Grain ids are renumbered 0..N-1 in order of distance to the centre; the
circles keep their grains' order.
"""
import csv
import json
import math
import os
import sys


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    src, out, n = sys.argv[1], sys.argv[2], int(sys.argv[3])
    meta = json.load(open(os.path.join(src, 'packing.json')))
    lx, ly = float(meta['Lx']), float(meta['Ly'])
    grains = list(csv.DictReader(open(os.path.join(src, 'grains.csv'))))
    if not 0 < n <= len(grains):
        sys.exit('subset_packing.py: N = %d is not in 1..%d (the grains of %s)' % (n, len(grains), src))

    def distance(g):
        dx = float(g['x']) - 0.5 * lx
        dy = float(g['y']) - 0.5 * ly
        return math.hypot(dx - lx * round(dx / lx), dy - ly * round(dy / ly))

    kept = sorted(grains, key=distance)[:n]
    new_id = {int(float(g['id'])): k for k, g in enumerate(kept)}
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, 'grains.csv'), 'w', newline='') as f:
        w = csv.DictWriter(f, fieldnames=list(grains[0].keys()))
        w.writeheader()
        for g in kept:
            w.writerow(dict(g, id=new_id[int(float(g['id']))]))
    circles = [c for c in csv.DictReader(open(os.path.join(src, 'circles.csv'))) if int(float(c['id'])) in new_id]
    circles.sort(key=lambda c: new_id[int(float(c['id']))])
    with open(os.path.join(out, 'circles.csv'), 'w', newline='') as f:
        w = csv.DictWriter(f, fieldnames=list(circles[0].keys()))
        w.writeheader()
        for c in circles:
            w.writerow(dict(c, id=new_id[int(float(c['id']))]))
    meta['n_grains'] = n
    # the statistics the packing's readers check against its grains
    stats = meta.get('stats', {})
    r0 = [float(g['r0']) for g in kept]
    per_grain = [sum(1 for c in circles if new_id[int(float(c["id"]))] == k) for k in range(n)]
    if 'r0' in stats:
        stats['r0'].update(min=min(r0), max=max(r0), mean=sum(r0) / n)
    if 'circles_per_grain' in stats:
        stats['circles_per_grain'].update(min=min(per_grain), max=max(per_grain), mean=sum(per_grain) / n)
    if 'solid_fraction' in stats:
        stats['solid_fraction'] = sum(float(g['area']) for g in kept) / (lx * ly)
    json.dump(meta, open(os.path.join(out, 'packing.json'), 'w'), indent=2)
    print('subset_packing: %d of %d grains (%d circles) of %s: %s' % (n, len(grains), len(circles), src, out))


main()
