# The two specimens of the Yade-rockdem comparison, made by Yade's own generator and written as
# 'x y z r' rows in metres (ymport.textExt's format, which rockdem reads with packing: file):
# a 50 x 100 mm cylinder of mean radius 1.58 mm and a 50 x 25 mm disc with 20-degree loading
# flats at +-y, mean radius 1.0 mm; pack.randomDensePack, rRelFuzz 1/3, a periodic cell of
# 2,000 spheres tiled (spheresInCell), seed 1.
# usage: yade -n -x -j1 jcfpm_pack.py OUTPUT_FOLDER
import math
import sys

from yade import pack

folder = sys.argv[1]


def write(name, sp):
    with open('%s/%s.txt' % (folder, name), 'w') as f:
        f.write('# x y z r [m], yade.pack.randomDensePack seed 1\n')
        for centre, r in sp:
            f.write('%.9e %.9e %.9e %.9e\n' % (centre[0], centre[1], centre[2], r))
    print(name, len(sp))


cylinder = pack.inCylinder((0, 0, 0), (0, 0, 0.1), 0.025)
write('cylinder', pack.randomDensePack(cylinder, radius=1.58e-3, rRelFuzz=1 / 3.,
                                       spheresInCell=2000, returnSpherePack=True, seed=1))
flat = 0.025 * math.cos(math.radians(10.0))
disc = pack.inCylinder((0, 0, 0), (0, 0, 0.025), 0.025) & pack.inAlignedBox(
    (-0.03, -flat, -0.01), (0.03, flat, 0.035))
write('disc', pack.randomDensePack(disc, radius=1.0e-3, rRelFuzz=1 / 3., spheresInCell=2000,
                                   returnSpherePack=True, seed=1))
