#!/usr/bin/python3
"""The same-state shear of both codes side by side (bench/peers/yade/README.md).

  same_state_table.py CASE_DIR ...

Each CASE_DIR holds ours/shear.csv (in.biaxial) and yade.csv (same_state_shear.py from the
restated consolidated state). Per case: q/p at eps_a 0.01, the peak q/p, the mean q/p
after the peak (rows with eps_a >= half the shorter curve's last eps_a: 0.075-0.15 for
a shear to 0.15), the largest contraction eps_v, ours / YADE, and the mean difference
ours - YADE over the cases with its standard error.
"""
import csv
import math
import os
import sys


def curve(path):
    rows = list(csv.DictReader(open(path)))
    return [float(r['eps_a']) for r in rows], [float(r['q_over_p']) for r in rows], [float(r['eps_v']) for r in rows]


def at(e, y, x):
    for i in range(1, len(e)):
        if e[i] >= x:
            t = (x - e[i - 1]) / (e[i] - e[i - 1])
            return y[i - 1] + t * (y[i] - y[i - 1])
    return float('nan')


def metrics(e, q, ev, end):
    kept = [k for k in range(len(e)) if e[k] <= end + 1e-9]
    post = [q[k] for k in kept if e[k] >= 0.5 * end]
    return at(e, q, 0.01), max(q[k] for k in kept), sum(post) / len(post), max(ev[k] for k in kept)


NAMES = ('q/p at 0.01', 'peak q/p', 'post-peak q/p', 'max contraction')


def main():
    cases = sys.argv[1:]
    if not cases:
        sys.exit(__doc__)
    gaps = [[] for _ in NAMES]
    print('| case | ' + ' | '.join(n + ', ours / YADE' for n in NAMES) + ' |')
    print('|---' * (len(NAMES) + 1) + '|')
    for c in cases:
        ours, yade = curve(os.path.join(c, 'ours', 'shear.csv')), curve(os.path.join(c, 'yade.csv'))
        end = min(ours[0][-1], yade[0][-1])
        mo, my = metrics(*ours, end), metrics(*yade, end)
        for k in range(len(NAMES)):
            gaps[k].append(mo[k] - my[k])
        print('| %s | %s |' % (os.path.basename(c.rstrip('/')),
                               ' | '.join(('%.4f / %.4f' if k < 3 else '%.5f / %.5f') % (mo[k], my[k]) for k in range(len(NAMES)))))
    n = len(cases)
    cells = []
    for k in range(len(NAMES)):
        m = sum(gaps[k]) / n
        se = math.sqrt(sum((g - m)**2 for g in gaps[k]) / (n - 1) / n) if n > 1 else float('nan')
        cells.append(('%+.4f ± %.4f' if k < 3 else '%+.5f ± %.5f') % (m, se))
    print('| ours − YADE, mean ± SE over %d | %s |' % (n, ' | '.join(cells)))


main()
