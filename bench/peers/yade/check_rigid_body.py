# -*- coding: utf-8 -*-
"""Analytic checks of the YADE cross-check's rigid bodies (bench/peers/yade/README.md).

  yade -n -j1 -x check_rigid_body.py

1. The union-of-circles body of packing_scene.circle_union_body against the exact values
   of one circle (area pi r^2, polar moment pi r^4 / 2) and of two disjoint circles
   (parallel axes), and the same grid sum with the cells' own polar moment added as
   n/6 instead of n h^4/6 (the slip of units that made an earlier cross-check's clumps
   ~7000 times too hard to turn: see docs/verification.md, "Clumps under shear").
2. A packing_scene clump of two circles under a constant pure torque tau for n steps:
   omega = tau n dt / I and the centre still.
Prints each value against its exact one and exits 1 if one is off by more than its
tolerance.
"""
import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))
import packing_scene  # noqa: E402
from yade.minieigenHP import Vector3  # noqa: E402

failures = []


def check(name, value, exact, rel_tol):
	err = abs(value - exact) / abs(exact)
	ok = err <= rel_tol
	print('%-58s %.6e  exact %.6e  rel. error %.1e (tolerance %.0e) %s' % (name, value, exact, err, rel_tol, 'ok' if ok else 'FAILS'))
	if not ok:
		failures.append(name)


def units_slip_polar(circles):
	"""The grid sum with each cell's own polar moment counted as n/6 instead of n h^4/6."""
	h, n, sx, sy, sxx = packing_scene.circle_union_cells(circles)
	return (sxx - (sx * sx + sy * sy) / n + n / 6.0) * h * h


r = 6.5e-3
one = [(0.0, 0.0, r)]
cx, cy, area, polar = packing_scene.circle_union_body(one, 1.0)
# The midpoint rule misses or adds cells along the rim: an error of order h / r.
check('one circle: area', area, math.pi * r * r, 2e-3)
check('one circle: polar moment about the centre', polar, 0.5 * math.pi * r**4, 4e-3)
pair = [(-4e-3, 1e-3, 3e-3), (3.5e-3, 0.0, 2.5e-3)]
a1, a2 = math.pi * 3e-3**2, math.pi * 2.5e-3**2
gx, gy = (a1 * -4e-3 + a2 * 3.5e-3) / (a1 + a2), a1 * 1e-3 / (a1 + a2)
exact = sum(math.pi * c[2]**2 * (0.5 * c[2]**2 + (c[0] - gx)**2 + (c[1] - gy)**2) for c in pair)
cx, cy, area, polar = packing_scene.circle_union_body(pair, 1.0)
check('two disjoint circles: area', area, a1 + a2, 2e-3)
check('two disjoint circles: polar moment about their centre', polar, exact, 4e-3)
check('two disjoint circles: centre x (relative to the spacing)', cx + 7.5e-3, gx + 7.5e-3, 1e-3)
slip = units_slip_polar(one)
print('one circle, cell moment without its area factor: polar moment %.4e = %.0f times the exact %.4e' %
      (slip, slip / (0.5 * math.pi * r**4), 0.5 * math.pi * r**4))

# A clump in YADE under a pure torque.
folder = tempfile.mkdtemp(prefix='fdem_yade_check_')
with open(os.path.join(folder, 'packing.json'), 'w') as f:
	f.write('{"Lx": 0.1, "Ly": 0.1, "thickness": 1.0, "density": 2650.0}\n')
with open(os.path.join(folder, 'circles.csv'), 'w') as f:
	f.write('id,x,y,r\n' + ''.join('0,%.17g,%.17g,%.17g\n' % (0.05 + x, 0.05 + y, rr) for x, y, rr in pair))
with open(os.path.join(folder, 'grains.csv'), 'w') as f:
	f.write('id,x,y,theta,r0,area,mass,inertia\n0,0,0,0,0,0,0,0\n')  # unused by mass 'circles'
pk = packing_scene.Packing(folder)
tags, bodies = packing_scene.build(pk, mass='circles')
body = O.bodies[bodies[0]]
mass_ok, inertia = body.state.mass, body.state.inertia[2]
check('YADE clump: mass = density t area', mass_ok, 2650.0 * area, 1e-12)
tau, steps = 1e-3, 1000
O.dt = 1e-6
c0 = Vector3(body.state.pos)
O.forces.setPermT(bodies[0], Vector3(0, 0, tau))
O.run(steps, True)
check('YADE clump under torque: omega = tau n dt / I', body.state.angVel[2], tau * steps * O.dt / inertia, 1e-9)
print('YADE clump under torque: centre moved by %.1e m' % (body.state.pos - c0).norm())
if (body.state.pos - c0).norm() > 1e-15:
	failures.append('centre moved')
print('check_rigid_body: %s' % ('all checks hold' if not failures else 'FAILED: ' + ', '.join(failures)))
sys.stdout.flush()
os._exit(1 if failures else 0)
