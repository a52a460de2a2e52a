# -*- coding: utf-8 -*-
"""YADE side of the step-level cross-check (bench/peers/yade/README.md).

  yade -n -j1 -x prescribed_steps.py PACKING_DIR OUT_DIR --dt DT --steps K ... [options]

The grains of a packing folder at rest (packing_scene.py), a constant homogeneous strain
rate on x and y (no boundary controller, no global damping), and after each requested
step every contact (atom tags, normal, normal and tangential force on the sphere of the
higher tag, overlap) and every sphere (position, velocity less the homogeneous field at
its body's centre, angular velocity), as CSV files that compare_steps.py reads beside the
LIGGGHTS ones of in.prescribed_steps.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))
import packing_scene  # noqa: E402
from yade.minieigenHP import Matrix3  # noqa: E402


def parse(argv):
	ap = argparse.ArgumentParser(prog='yade -n -x prescribed_steps.py')
	ap.add_argument('packing')
	ap.add_argument('out')
	ap.add_argument('--dt', type=float, required=True, help='time step [s]: the LIGGGHTS run\'s')
	ap.add_argument('--steps', type=int, nargs='+', required=True, help='steps after which the state is written')
	ap.add_argument('--erate-x', type=float, default=0.0, help='(dLx/dt)/Lx [1/s]')
	ap.add_argument('--erate-y', type=float, default=-1.0, help='(dLy/dt)/Ly [1/s]')
	ap.add_argument('--kn', type=float, default=4e8)
	ap.add_argument('--kt-kn', type=float, default=0.75)
	ap.add_argument('--mu', type=float, default=0.5)
	ap.add_argument('--mass', choices=['packing', 'circles'], default='packing')
	ap.add_argument('--mass-scale', type=float, default=1.0,
	                help='multiplies every mass and inertia (1e12: bodies that only follow the field)')
	return ap.parse_args(argv)


def write_state(out, step, tag_of):
	os.makedirs(out, exist_ok=True)
	path = os.path.join(out, 'contacts.%d.csv' % step)
	with open(path + '.part', 'w') as f:
		f.write('# yade contacts step=%d lx=%.17g ly=%.17g\n' % (step, O.cell.hSize[0, 0], O.cell.hSize[1, 1]))
		f.write('sphere_p,sphere_q,nx,ny,fnx,fny,ftx,fty,overlap\n')
		for i in O.interactions:
			if not i.isReal:
				continue
			p, q = tag_of[i.id1], tag_of[i.id2]
			s = 1.0 if p < q else -1.0  # YADE's forces act on the second sphere
			n, fn, ft = i.geom.normal, i.phys.normalForce, i.phys.shearForce
			f.write('%d,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n' %
			        (min(p, q), max(p, q), s * n[0], s * n[1], s * fn[0], s * fn[1], s * ft[0], s * ft[1], i.geom.penetrationDepth))
	os.replace(path + '.part', path)
	path = os.path.join(out, 'spheres.%d.csv' % step)
	grad = O.cell.velGrad
	with open(path + '.part', 'w') as f:
		f.write('# yade spheres step=%d\n' % step)
		f.write('tag,x,y,vx,vy,omega\n')
		for sid, tag in sorted(tag_of.items(), key=lambda t: t[1]):
			s = O.bodies[sid]
			c = packing_scene.body_state(s).pos
			f.write('%d,%.17g,%.17g,%.17g,%.17g,%.17g\n' % (tag, s.state.pos[0], s.state.pos[1], s.state.vel[0] - grad[0, 0] * c[0],
			                                                 s.state.vel[1] - grad[1, 1] * c[1], s.state.angVel[2]))
	os.replace(path + '.part', path)


def first_step_like_velocity_verlet(bodies):
	"""Step 1. From rest, YADE's leapfrog kicks a body by F dt / m in its first step, LAMMPS's
	velocity Verlet by F dt / 2m: with every mass and inertia doubled for that one step,
	both codes take the same first step (and no tangential spring moves in it, since the
	bodies are at rest while the contacts are evaluated)."""
	for bid in bodies:
		st = O.bodies[bid].state
		st.mass, st.inertia = 2 * st.mass, 2 * st.inertia
	O.run(1, True)
	for bid in bodies:
		st = O.bodies[bid].state
		st.mass, st.inertia = 0.5 * st.mass, 0.5 * st.inertia


def main():
	a = parse(sys.argv[1:])
	pk = packing_scene.Packing(a.packing)
	tag_of, bodies = packing_scene.build(pk, kn=a.kn, kt_kn=a.kt_kn, mu=a.mu, en=1.0, mass=a.mass, mass_scale=a.mass_scale)
	O.dt = a.dt
	O.cell.velGrad = Matrix3(a.erate_x, 0, 0, 0, a.erate_y, 0, 0, 0, 0)
	first_step_like_velocity_verlet(bodies)
	done = 1
	if 1 in a.steps:
		write_state(a.out, 1, tag_of)
	for step in sorted(set(a.steps) - {1}):
		O.run(step - done, True)
		done = step
		write_state(a.out, step, tag_of)
	print('prescribed_steps: %d spheres, %d bodies, dt %.6g s, states after steps %s' % (len(tag_of), len(bodies), O.dt, sorted(set(a.steps))))


main()
