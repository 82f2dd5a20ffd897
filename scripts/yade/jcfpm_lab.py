# Yade 2023 JCFpm UCS or Brazilian test on a text packing ('x y z r' rows in metres), for the
# side-by-side comparison with rockdem on the same packings (scripts/jcfpm-compare.sh).
# usage: yade -n -x -j1 jcfpm_lab.py ucs|brazilian SPHERES.txt OUT.yaml E KS_KN T C PHI_DEG
#        DENSITY GAMMA STRAIN_RATE DAMPING [platens|strainer]
# JCFpm (Scholtes & Donze 2013): bonds made at the first step within GAMMA x (R1 + R2), then the
# detection factor is reset to 1, so new contacts form only on touch; kn = 2 E R1 R2/(R1 + R2),
# ks = KS_KN kn, bond strengths T and C times pi min(R1, R2)^2, friction angle PHI_DEG for the
# bonds' envelope and for contacts alike. Local damping DAMPING, dt = 0.7 PWaveTimeStep.
# Both tests load between two frictionless rigid platens closing at STRAIN_RATE x the loaded
# length, as rockdem's do. UCS: the cylinder (axis z); sigma = F / (pi R^2), R the packing's
# radius; E and nu fitted between 10 % and 50 % of the peak on the strains of the central half
# (axial from the z displacements, lateral from the radial ones). Brazilian: the disc (axis z,
# flats at +-y) closed along y; sigma_t = k 2 F/(pi D t) with the flats' factor k of Wang et al.
# (2004), as rockdem reports it. With `strainer` (UCS only) the cylinder is loaded instead by
# Yade's UniaxialStrainer, which drives the end layers of spheres (uniaxialTestFeatures) and
# takes the stress on them: ends glued to the loading, as rough platens. Writes OUT.yaml.
import math
import sys
import time

from yade import utils, ymport

test, spheres, out = sys.argv[1], sys.argv[2], sys.argv[3]
E, ks_kn, t_bond, c_bond, phi, density, gamma, rate, damping = map(float, sys.argv[4:13])
ends = sys.argv[13] if len(sys.argv) > 13 else 'platens'
if ends not in ('platens', 'strainer') or (ends == 'strainer' and test != 'ucs'):
    sys.exit('jcfpm_lab: the loading is platens, or strainer for the UCS')

mat = O.materials.append(
    JCFpmMat(type=1, young=E, poisson=ks_kn, density=density, frictionAngle=math.radians(phi),
             tensileStrength=t_bond, cohesion=c_bond))
O.bodies.append(ymport.textExt(spheres, 'x_y_z_r', material=mat))
ids = [b.id for b in O.bodies]
n = len(ids)
xs = [O.bodies[i].state.pos for i in ids]
radius = {i: O.bodies[i].shape.radius for i in ids}
zmin = min(p[2] - radius[i] for i, p in zip(ids, xs))
zmax = max(p[2] + radius[i] for i, p in zip(ids, xs))
ymin = min(p[1] - radius[i] for i, p in zip(ids, xs))
ymax = max(p[1] + radius[i] for i, p in zip(ids, xs))
rmax = max(math.hypot(p[0], p[1]) + radius[i] for i, p in zip(ids, xs))

collider = InsertionSortCollider([Bo1_Sphere_Aabb(aabbEnlargeFactor=gamma, label='bo1'),
                                  Bo1_Wall_Aabb()])
loop = InteractionLoop(
    [Ig2_Sphere_Sphere_ScGeom(interactionDetectionFactor=gamma, label='ig2'), Ig2_Wall_Sphere_ScGeom()],
    [Ip2_JCFpmMat_JCFpmMat_JCFpmPhys(cohesiveTresholdIteration=1), Ip2_FrictMat_FrictMat_FrictPhys()],
    [Law2_ScGeom_JCFpmPhys_JointedCohesiveFrictionalPM(), Law2_ScGeom_FrictPhys_CundallStrack()])

samples = []
# Frictionless rigid platens, as rockdem's (loading.platen_friction 0): a FrictMat of no
# friction, so that the wall contacts are Cundall-Strack springs of kn = E r without cohesion.
platen = O.materials.append(FrictMat(young=E, poisson=ks_kn, frictionAngle=0.0, density=density))


def platens(axis, low, high, speed):
    walls = [utils.wall(low, axis=axis, sense=1, material=platen),
             utils.wall(high, axis=axis, sense=-1, material=platen)]
    O.bodies.append(walls)
    for w, sign in zip(walls, (1, -1)):
        v = [0, 0, 0]
        v[axis] = sign * speed
        w.state.vel = v
        w.state.blockedDOFs = 'xyzXYZ'
    return walls


def platen_force(walls, axis):
    return 0.5 * (abs(O.forces.f(walls[0].id)[axis]) + abs(O.forces.f(walls[1].id)[axis]))


if test == 'ucs':
    height = zmax - zmin
    centre = 0.5 * (zmin + zmax)
    if ends == 'strainer':
        features = utils.uniaxialTestFeatures(axis=2)
        strainer = UniaxialStrainer(strainRate=-rate, axis=2, asymmetry=0,
                                    posIds=features['posIds'], negIds=features['negIds'],
                                    crossSectionArea=features['area'], blockDisplacements=False,
                                    blockRotations=False, setSpeeds=True)
        O.engines = [ForceResetter(), collider, loop, strainer, NewtonIntegrator(damping=damping)]
    else:
        walls = platens(2, zmin, zmax, 0.5 * rate * height)
        area = math.pi * rmax * rmax
        O.engines = [ForceResetter(), collider, loop, NewtonIntegrator(damping=damping)]
    gauge = [i for i, p in zip(ids, xs) if abs(p[2] - centre) < 0.25 * height]
    start = {i: O.bodies[i].state.pos for i in gauge}

    def gauge_strains():
        # least-squares slopes of dz against z and of the radial displacement against rho
        szz = sz = sr = srr = 0.0
        for i in gauge:
            p0, p = start[i], O.bodies[i].state.pos
            dz, z = p[2] - p0[2], p0[2] - centre
            szz += z * z
            sz += z * dz
            rho0 = math.hypot(p0[0], p0[1])
            rho = math.hypot(p[0], p[1])
            sr += rho0 * (rho - rho0)
            srr += rho0 * rho0
        return sz / szz, sr / srr

    def stress():
        if ends == 'strainer':
            return -strainer.avgStress  # compression positive
        return platen_force(walls, 2) / area
else:
    # two platens closing along y; the disc's thickness along z
    thickness = zmax - zmin
    diameter = 2.0 * rmax
    walls = platens(1, ymin, ymax, 0.5 * rate * diameter)
    O.engines = [ForceResetter(), collider, loop, NewtonIntegrator(damping=damping)]
    alpha = 0.5 * math.radians(20.0)
    ca, sinc = math.cos(alpha), math.sin(alpha) / alpha
    k_flat = (2 * ca ** 3 + ca + sinc) ** 2 / (8 * (ca + sinc)) / sinc

    def stress():
        return k_flat * 2.0 * platen_force(walls, 1) / (math.pi * diameter * thickness)

O.dt = 0.7 * utils.PWaveTimeStep()
O.step()  # makes the bonds; from now on new contacts form only on touch (Yade's idiom)
bo1.aabbEnlargeFactor = 1.0
ig2.interactionDetectionFactor = 1.0
bonds = sum(1 for i in O.interactions if i.isReal and hasattr(i.phys, 'isCohesive')
            and i.phys.isCohesive)
peak = 0.0
wall = time.time()
steps = 0
while True:
    O.run(50, True)
    steps += 50
    s = stress()
    if test == 'ucs':
        axial, lateral = gauge_strains()
        samples.append((-axial, lateral, s))
    else:
        samples.append((0.0, 0.0, s))
    peak = max(peak, s)
    if steps % 2000 == 0:
        print('jcfpm_lab: step %d stress %.4g Pa peak %.4g Pa' % (steps, s, peak), flush=True)
    if steps >= 5000 and peak <= 0.0:
        sys.exit('jcfpm_lab: no compressive load after 5,000 steps: the loading runs the wrong way')
    if peak > 0 and s < 0.7 * peak and steps > 2000:
        break
    if steps > 2000000:
        break
wall = time.time() - wall
result = {'test': test, 'spheres': n, 'bonds': bonds, 'steps': steps, 'dt': O.dt,
          'wall_seconds': wall, 'particle_steps_per_second': n * steps / wall}
if test == 'ucs':
    result['sigma_c'] = peak
    at_peak = max(range(len(samples)), key=lambda k: samples[k][2])
    window = [p for p in samples[:at_peak] if 0.1 * peak <= p[2] <= 0.5 * peak]
    ea = [p[0] for p in window]
    el = [p[1] for p in window]
    st = [p[2] for p in window]
    m = len(window)
    mean = lambda v: sum(v) / len(v)

    def slope(x, y):
        mx, my = mean(x), mean(y)
        return sum((a - mx) * (b - my) for a, b in zip(x, y)) / sum((a - mx) ** 2 for a in x)
    result['E'] = slope(ea, st)
    result['nu'] = slope(ea, el)
    result['fit_samples'] = m
else:
    result['sigma_t'] = peak
    result['flat_factor'] = k_flat
with open(out, 'w') as f:
    for key, value in result.items():
        f.write('%s: %s\n' % (key, value))
print(result)
