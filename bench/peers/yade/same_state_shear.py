# -*- coding: utf-8 -*-
"""YADE side of the same-state shear (bench/peers/yade/README.md).

  yade -n -j1 -x same_state_shear.py PACKING_DIR OUT.csv [options]

The grains of a (restated, consolidated) packing folder at rest (packing_scene.py), sheared
as in.fdem_shear shears them: Ly shrinks at the constant logarithmic rate --rate, sigma_xx
is held at --p by YADE's PeriTriaxController (dynamic cell), mu = --mu, no global damping,
until eps_a = 1 - Ly/Ly0 reaches --eps-max. Writes the CSV with the column names of
shear.csv that fdem_metrics reads (step, time, eps_a, eps_v, sxx, syy, sxy, p, q,
q_over_p, n_contacts), stresses per unit thickness, compression positive.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))
import packing_scene  # noqa: E402
from yade.minieigenHP import Vector3  # noqa: E402
from yade.wrapper import PeriTriaxController, PyRunner  # noqa: E402


def parse(argv):
	ap = argparse.ArgumentParser(prog='yade -n -x same_state_shear.py')
	ap.add_argument('packing')
	ap.add_argument('csv')
	ap.add_argument('--p', type=float, default=1e6, help='lateral stress sigma_xx held [Pa]')
	ap.add_argument('--rate', type=float, default=1.0, help='axial logarithmic strain rate [1/s]')
	ap.add_argument('--eps-max', type=float, default=0.15)
	ap.add_argument('--mu', type=float, default=0.5)
	ap.add_argument('--kn', type=float, default=4e8)
	ap.add_argument('--kt-kn', type=float, default=0.75)
	ap.add_argument('--en', type=float, default=0.72, help='restitution of the normal dashpot (1: none)')
	ap.add_argument('--mass', choices=['packing', 'circles'], default='packing')
	ap.add_argument('--dt', type=float, default=0.0, help='time step [s]; 0: 0.2 sqrt(m_min/kn)')
	ap.add_argument('--out-every', type=float, default=0.0025, help='CSV rows every this much eps_a')
	return ap.parse_args(argv)


COLUMNS = 'step,time,eps_a,eps_v,sxx,syy,sxy,p,q,q_over_p,n_contacts'


class Shear:
	def __init__(self, a, pk, bodies):
		self.a, self.pk, self.bodies = a, pk, bodies
		self.ly0 = O.cell.hSize[1, 1]
		self.area0 = O.cell.hSize[0, 0] * self.ly0
		self.next_row = 0.0
		self.f = open(a.csv + '.part', 'w')
		self.f.write(COLUMNS + '\n')

	def eps_a(self):
		return 1.0 - O.cell.hSize[1, 1] / self.ly0

	def row(self):
		sxx, syy, sxy, n = packing_scene.stress_2d(self.pk, self.bodies)
		p = 0.5 * (sxx + syy)
		q = math.hypot(0.5 * (sxx - syy), sxy)
		ev = 1.0 - O.cell.hSize[0, 0] * O.cell.hSize[1, 1] / self.area0
		self.f.write('%d,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%d\n' %
		             (O.iter, O.time, self.eps_a(), ev, sxx, syy, sxy, p, q, q / p if p else float('nan'), n))
		self.f.flush()

	def monitor(self):
		e = self.eps_a()
		if e >= self.next_row - 1e-12:
			self.row()
			while self.next_row <= e + 1e-12:
				self.next_row += self.a.out_every
		if e >= self.a.eps_max:
			O.pause()

	def close(self):
		self.f.close()
		os.replace(self.a.csv + '.part', self.a.csv)


def main():
	a = parse(sys.argv[1:])
	pk = packing_scene.Packing(a.packing)
	tag_of, bodies = packing_scene.build(pk, kn=a.kn, kt_kn=a.kt_kn, mu=a.mu, en=a.en, mass=a.mass)
	m_min = min(O.bodies[b].state.mass for b in bodies)
	O.dt = a.dt if a.dt > 0 else 0.2 * math.sqrt(m_min / a.kn)
	lz = O.cell.hSize[2, 2]
	goal = -a.p * pk.thickness / lz  # YADE's stress: 3D, tension positive
	mass = sum(O.bodies[b].state.mass for b in bodies)
	# x: stress-controlled; y: strain-controlled toward a goal it never reaches, at its
	# strain-rate limit, which is the shear rate.
	O.engines = O.engines[:-1] + [
	        PeriTriaxController(label='triax', dynCell=True, mass=mass, stressMask=1, goal=Vector3(goal, -10.0, 0),
	                            maxStrainRate=Vector3(max(10 * a.rate, 0.5), a.rate, 0), globUpdate=1),
	        O.engines[-1],
	]
	shear = Shear(a, pk, bodies)
	O.engines = O.engines + [PyRunner(command='SHEAR.monitor()', iterPeriod=10)]
	globals()['SHEAR'] = shear  # PyRunner commands run in the script's namespace
	O.run(1, True)
	shear.row()
	shear.next_row = a.out_every
	O.run(-1, True)
	shear.row()
	shear.close()
	print('same_state_shear: %d bodies, dt %.6g s, eps_a %.4f after %d steps: %s' % (len(bodies), O.dt, shear.eps_a(), O.iter, a.csv))


main()
