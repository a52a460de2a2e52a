# -*- coding: utf-8 -*-
"""A FourierDEM packing folder as a YADE scene (bench/peers/yade/README.md).

Imported by the YADE drivers of this folder (run by `yade -n -x`). Every grain becomes a
YADE clump of its ODEC circles (a single sphere when it has one circle), at rest, in a
periodic cell of the packing's size, with all centres at z = 0 and only x, y and the
rotation about z free. The rigid body of a grain is one of two:

* `packing` (default): the packing's centre of mass, mass and polar inertia (grains.csv:
  the Fourier contour's, as fdem/insert gives them to the LIGGGHTS bodies);
* `circles`: the union of the grain's circles, integrated on a grid (centre of mass, area,
  polar moment), what a YADE user who has only the circles would build.

YADE puts a clump at the mass-weighted centre of its member spheres. An extra member that
touches nothing (collision mask 0) of the members' total mass, placed at 2c - (their
centre), moves that centre to c exactly; mass and inertia are then overwritten.

Contacts: linear springs kn and kt = kt_kn kn for every pair (constant, as the project's
hooke/stiffness), Coulomb friction mu, a normal dashpot of restitution en for a pair of
mean-mass bodies (en = 1: none), no tangential dashpot.
"""
import csv
import json
import math
import os

import numpy
from yade import utils
from yade.minieigenHP import Matrix3, Vector3
from yade.wrapper import (Bo1_Sphere_Aabb, ForceResetter, FrictViscoMat, Ig2_Sphere_Sphere_ScGeom, InsertionSortCollider,
                          InteractionLoop, Ip2_FrictViscoMat_FrictViscoMat_FrictViscoPhys,
                          Law2_ScGeom_FrictViscoPhys_CundallStrackVisco, NewtonIntegrator)


class Packing:
	"""The files of a packing folder that the scene needs."""

	def __init__(self, folder):
		meta = json.load(open(os.path.join(folder, 'packing.json')))
		self.lx, self.ly = float(meta['Lx']), float(meta['Ly'])
		self.thickness = float(meta.get('thickness', 1.0))
		self.density = float(meta.get('density', 2650.0))
		self.grains = {}
		for r in csv.DictReader(open(os.path.join(folder, 'grains.csv'))):
			self.grains[int(float(r['id']))] = (float(r['x']), float(r['y']), float(r['mass']), float(r['inertia']))
		# sphere k of circles.csv (0-based row) is LIGGGHTS atom tag k + 1: fdem/insert keeps the order
		self.circles = {}
		for k, r in enumerate(csv.DictReader(open(os.path.join(folder, 'circles.csv')))):
			self.circles.setdefault(int(float(r['id'])), []).append((k + 1, float(r['x']), float(r['y']), float(r['r'])))


def circle_union_cells(circles, cells=40000):
	"""Midpoint integration of the union of circles (x, y, r) on a square grid of about
	`cells` cells over their bounds: (cell side h, cell count n, sum of x, of y, of x^2 + y^2
	over the cells inside)."""
	c = numpy.asarray(circles, dtype=float)
	lo, hi = (c[:, :2] - c[:, 2:]).min(axis=0), (c[:, :2] + c[:, 2:]).max(axis=0)
	h = math.sqrt(numpy.prod(hi - lo) / cells)
	x, y = numpy.meshgrid(lo[0] + h * (numpy.arange(math.ceil((hi[0] - lo[0]) / h)) + 0.5),
	                      lo[1] + h * (numpy.arange(math.ceil((hi[1] - lo[1]) / h)) + 0.5))
	inside = numpy.zeros(x.shape, dtype=bool)
	for cx, cy, r in c:
		inside |= (x - cx)**2 + (y - cy)**2 < r * r
	x, y = x[inside], y[inside]
	return h, int(x.size), float(x.sum()), float(y.sum()), float((x * x + y * y).sum())


def circle_union_body(circles, mass_per_area, cells=40000):
	"""Centre of mass, mass and polar inertia about it of the union of circles (x, y, r).
	A cell of side h carries the area h^2 and, about its own centre, the polar moment h^4/6."""
	h, n, sx, sy, sxx = circle_union_cells(circles, cells)
	cx, cy = sx / n, sy / n
	polar = (sxx - n * (cx * cx + cy * cy)) * h * h + n * h**4 / 6.0
	return cx, cy, mass_per_area * n * h * h, mass_per_area * polar


def damping_ratio(en):
	"""The damping ratio of a linear spring-dashpot whose binary collision has restitution en."""
	if not 0 < en <= 1:
		raise ValueError('restitution en must be in (0, 1], got %g' % en)
	return 0.0 if en == 1 else -math.log(en) / math.sqrt(math.pi**2 + math.log(en)**2)


def build(pk, kn=4e8, kt_kn=0.75, mu=0.5, en=1.0, mass='packing', mass_scale=1.0):
	"""Fills O with the packing's grains and the contact engines (no boundary controller).
	Returns (tag_of: YADE sphere id -> LIGGGHTS atom tag, the bodies' YADE ids)."""
	all_r = [c[3] for cs in pk.circles.values() for c in cs]
	verlet = 0.5 * min(all_r)
	O.reset()
	O.periodic = True
	O.cell.setBox(pk.lx, pk.ly, 2.5 * (2 * max(all_r) + 2 * verlet))
	zeta = damping_ratio(en)
	friction = math.atan(mu)
	materials = {}

	def material(r, density=1.0):
		key = (round(r, 14), density)
		if key not in materials:
			materials[key] = O.materials.append(
			        FrictViscoMat(young=kn / r, poisson=kt_kn, betan=zeta, frictionAngle=friction, density=density))
		return materials[key]

	tag_of, bodies = {}, []
	mass_per_area = pk.density * pk.thickness
	for g in sorted(pk.circles):
		circles = pk.circles[g]
		if mass == 'packing':
			cx, cy, m, inertia = pk.grains[g]
		else:
			cx, cy, m, inertia = circle_union_body([c[1:] for c in circles], mass_per_area)
		m, inertia = m * mass_scale, inertia * mass_scale
		spheres = [utils.sphere((x, y, 0.0), r, material=material(r)) for _t, x, y, r in circles]
		if len(spheres) == 1:
			bid = O.bodies.append(spheres[0])
			ids = [bid]
		else:
			vol = [4.0 / 3.0 * math.pi * s.shape.radius**3 for s in spheres]
			mx = sum(v * s.state.pos[0] for v, s in zip(vol, spheres)) / sum(vol)
			my = sum(v * s.state.pos[1] for v, s in zip(vol, spheres)) / sum(vol)
			rg = 1e-3 * min(c[3] for c in circles)
			ghost = utils.sphere((2 * cx - mx, 2 * cy - my, 0.0), rg, mask=0,
			                     material=material(rg, sum(vol) / (4.0 / 3.0 * math.pi * rg**3)))
			bid, ids = O.bodies.appendClumped(spheres + [ghost])
			ids = ids[:len(spheres)]
			pos = O.bodies[bid].state.pos
			if math.hypot(pos[0] - cx, pos[1] - cy) > 1e-9 * pk.lx:
				raise RuntimeError('grain %d: clump centre (%.17g, %.17g) is not the centre of mass (%.17g, %.17g)' %
				                   (g, pos[0], pos[1], cx, cy))
			for sid in O.bodies[bid].shape.members.keys():
				O.bodies[sid].state.mass = m  # the normal dashpot reads the bodies' masses from the members
		body = O.bodies[bid]
		body.state.mass = m
		body.state.inertia = Vector3(inertia, inertia, inertia)  # only the z rotation is free
		body.state.blockedDOFs = 'zXY'
		for (tag, _x, _y, _r), sid in zip(circles, ids):
			tag_of[sid] = tag
		bodies.append(bid)
	O.engines = [
	        ForceResetter(),
	        InsertionSortCollider([Bo1_Sphere_Aabb()], verletDist=verlet),
	        InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictViscoMat_FrictViscoMat_FrictViscoPhys(kn=kn, kRatio=kt_kn)],
	                        [Law2_ScGeom_FrictViscoPhys_CundallStrackVisco()]),
	        NewtonIntegrator(damping=0.0, label='newton'),
	]
	return tag_of, bodies


def body_state(sphere):
	"""The state of the rigid body a sphere belongs to."""
	return O.bodies[sphere.clumpId].state if sphere.isClumpMember else sphere.state


def stress_2d(pk, bodies):
	"""In-plane Love-Weber stress per unit thickness (compression positive) with branch
	vectors between body centres: sum f (x) l / (Lx Ly t)."""
	h = O.cell.hSize
	s = [[0.0, 0.0], [0.0, 0.0]]
	n = 0
	for i in O.interactions:
		if not i.isReal:
			continue
		c1, c2 = body_state(O.bodies[i.id1]).pos, body_state(O.bodies[i.id2]).pos
		l = [c2[a] - c1[a] + sum(h[a, b] * i.cellDist[b] for b in range(3)) for a in range(2)]
		f = i.phys.normalForce + i.phys.shearForce  # on the second sphere
		for a in range(2):
			for b in range(2):
				s[a][b] += f[a] * l[b]
		n += 1
	area = h[0, 0] * h[1, 1] * pk.thickness
	return s[0][0] / area, s[1][1] / area, 0.5 * (s[0][1] + s[1][0]) / area, n
