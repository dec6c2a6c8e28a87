#!/usr/bin/env python3
"""Dense pseudo-2-D packing of polydisperse spheres for the DEM throughput comparison.

Writes N spheres in a doubly periodic box in the x-z plane (thesis Table 3.1 spheres: radius
0.5e-6 m +-10 % uniform, density 2605 kg/m^3), in the format the benderlab benchmark reads:

    # periodic box x_m=<Lx> z_m=<Lz>
    x_m,z_m,radius_m,vx_m_s,vz_m_s
    <one row per sphere, %.17g>

Construction (python3 standard library only, deterministic for a given --seed):
  1. radii r_i = R (1 + 0.1 u_i), u_i uniform in [-1, 1), R = 0.5e-6 m;
  2. the box area is sum(pi r_i^2) / area_fraction; the spheres sit on a triangular lattice of
     nx x nz >= 1.01 N sites (nz even, so that the lattice is periodic in z) scaled affinely
     to the box, N of them picked at random (>= 1 % vacancies, so that every N gets the same
     kind of disorder), each displaced at random by up to --perturbation * spacing;
  3. the soft-sphere energy sum over overlapping pairs of (1/2) overlap^2 is minimised at fixed
     box (FIRE, per-sphere velocity projection so that rattlers come to rest) until the rms
     residual force is below --tolerance times the mean contact force, or --max-iterations.
     This lattice-born packing jams near area fraction 0.862 (at 0.86 the overlaps relax away);
     at the default 0.87 it is just above: about 3.85 contacts per sphere (4.0 among the
     spheres that are not rattlers, ~4.5 % are), mean overlap ~6e-3 R, largest ~4e-2 R;
  4. velocities: Gaussian, zero total momentum, scaled to rms speed --velocity-rms (1e-3 m/s).
     No angular velocities (the spheres start without spin).

--lammps-data FILE also writes the same packing as a LAMMPS data file (atom_style sphere,
2-D in the x-y plane: packing z -> LAMMPS y).  The density column is the 3-D density
rho = m / (4/3 pi r^3): LAMMPS read_data turns it into the per-atom mass with 4/3 pi r^3 even
when `dimension 2` (checked on LAMMPS 29 Sep 2021 and in the current atom_vec_sphere.cpp),
so the LAMMPS mass equals the 3-D sphere mass; lammps_granular.in checks the total.
"""

import argparse
import math
import operator
import random
import sys
import time

NOMINAL_RADIUS_M = 0.5e-6
POLYDISPERSITY = 0.10
DENSITY_KG_M3 = 2605.0
MINIMISER_SKIN = 0.3  # Verlet skin of the minimiser, in units of the nominal radius


def lattice_shape(count):
    """(nx, nz) of the triangular lattice: nz even (periodic in z), nx nz = count when a
    factorisation gives a box of aspect ratio within 2 of square, else the smallest lattice with
    nx nz >= count (then nx nz - count random vacancies)."""
    ideal_nz = math.sqrt(count * 2.0 / math.sqrt(3.0))  # square box: nx = nz sqrt(3) / 2
    best = None
    for nz in range(2, count + 1, 2):
        if count % nz:
            continue
        nx = count // nz
        aspect = nz * math.sqrt(3.0) / (2.0 * nx)  # Lz / Lx
        badness = abs(math.log(aspect))
        if badness < math.log(2.0) and (best is None or badness < best[0]):
            best = (badness, nx, nz)
    if best:
        return best[1], best[2]
    nz = max(2, 2 * round(ideal_nz / 2.0))
    return max(1, math.ceil(count / nz)), nz


def triangular_sites(nx, nz, area):
    """nx x nz triangular lattice in a box of the given area whose aspect ratio makes the
    triangles equilateral. Returns (sites in row order, Lx, Lz, spacing)."""
    aspect = nz * math.sqrt(3.0) / (2.0 * nx)  # Lz / Lx
    lx = math.sqrt(area / aspect)
    lz = area / lx
    ax = lx / nx
    az = lz / nz
    sites = [((i + 0.5 * (j % 2)) * ax, (j + 0.5) * az) for j in range(nz) for i in range(nx)]
    return sites, lx, lz, ax


class Minimiser:
    """FIRE on E = sum 1/2 (r_i + r_j - d_ij)^2 over overlapping pairs, unit stiffness and mass,
    lengths in units of the nominal radius."""

    def __init__(self, x, z, r, lx, lz, skin=None):
        self.x, self.z, self.r = x, z, r
        self.lx, self.lz = lx, lz
        self.skin = MINIMISER_SKIN if skin is None else skin
        self.n = len(r)
        self.build()

    def build(self):
        """Verlet list of pairs closer than r_i + r_j + skin, each with its periodic shift (the
        positions are not wrapped during the minimisation, so the shifts stay valid)."""
        x, z, r, n, lx, lz = self.x, self.z, self.r, self.n, self.lx, self.lz
        rmax = max(r)
        cut = 2.0 * rmax + self.skin
        ncx = max(1, int(lx / cut))
        ncz = max(1, int(lz / cut))
        cells = {}
        for i in range(n):
            cx = int((x[i] % lx) / lx * ncx) % ncx
            cz = int((z[i] % lz) / lz * ncz) % ncz
            cells.setdefault((cx, cz), []).append(i)
        seen = set()
        I, J, SX, SZ, S, S2 = [], [], [], [], [], []
        skin = self.skin
        for (cx, cz), members in cells.items():
            neighbours = set()
            for dx in (-1, 0, 1):
                for dz in (-1, 0, 1):
                    neighbours.add(((cx + dx) % ncx, (cz + dz) % ncz))
            for key in neighbours:
                others = cells.get(key)
                if not others:
                    continue
                for i in members:
                    xi, zi, ri = x[i], z[i], r[i]
                    for j in others:
                        if j <= i:
                            continue
                        ddx = x[j] - xi
                        ddz = z[j] - zi
                        sx = -lx * round(ddx / lx)
                        sz = -lz * round(ddz / lz)
                        ddx += sx
                        ddz += sz
                        s = ri + r[j]
                        lim = s + skin
                        if ddx * ddx + ddz * ddz < lim * lim and (i, j) not in seen:
                            seen.add((i, j))
                            I.append(i)
                            J.append(j)
                            SX.append(sx)
                            SZ.append(sz)
                            S.append(s)
                            S2.append(s * s)
        self.pairs = (I, J, SX, SZ, S, S2)
        self.x0 = x[:]
        self.z0 = z[:]

    def maybe_rebuild(self):
        half = 0.5 * self.skin
        lim = half * half
        for xa, xb, za, zb in zip(self.x, self.x0, self.z, self.z0):
            dx = xa - xb
            dz = za - zb
            if dx * dx + dz * dz > lim:
                self.build()
                return

    def forces(self):
        x, z, n = self.x, self.z, self.n
        fx = [0.0] * n
        fz = [0.0] * n
        sqrt = math.sqrt
        contacts = 0
        overlap_sum = 0.0
        overlap_max = 0.0
        energy = 0.0
        for i, j, sx, sz, s, s2 in zip(*self.pairs):
            ddx = x[j] - x[i] + sx
            ddz = z[j] - z[i] + sz
            d2 = ddx * ddx + ddz * ddz
            if d2 < s2:
                d = sqrt(d2)
                h = s - d
                f = h / d
                gx = f * ddx
                gz = f * ddz
                fx[i] -= gx
                fz[i] -= gz
                fx[j] += gx
                fz[j] += gz
                contacts += 1
                overlap_sum += h
                energy += 0.5 * h * h
                if h > overlap_max:
                    overlap_max = h
        self.stats = dict(contacts=contacts, overlap_mean=overlap_sum / max(contacts, 1),
                          overlap_max=overlap_max, energy=energy)
        return fx, fz

    def run(self, tolerance, max_iterations, log):
        n = self.n
        mul = operator.mul
        dt, dt_max, alpha, alpha0, n_positive = 0.1, 0.45, 0.1, 0.1, 0
        vx = [0.0] * n
        vz = [0.0] * n
        fx, fz = self.forces()
        t0 = time.time()
        it = 0
        residual = float("inf")
        while True:
            f2 = sum(map(mul, fx, fx)) + sum(map(mul, fz, fz))
            mean_force = self.stats["overlap_mean"]  # unit stiffness: force = overlap
            residual = math.sqrt(f2 / n) / mean_force if mean_force > 0 else 0.0
            if it % 250 == 0 or residual < tolerance or it >= max_iterations:
                log("  iteration %5d  contacts/sphere %.3f  mean overlap %.3e R  "
                    "rms force / mean contact force %.3e  (%.1f s)"
                    % (it, 2.0 * self.stats["contacts"] / n, self.stats["overlap_mean"],
                       residual, time.time() - t0))
            if residual < tolerance or it >= max_iterations:
                break
            it += 1
            # semi-implicit Euler, then FIRE mixing
            vx = [v + dt * f for v, f in zip(vx, fx)]
            vz = [v + dt * f for v, f in zip(vz, fz)]
            dots = list(map(operator.add, map(mul, vx, fx), map(mul, vz, fz)))
            power = sum(dots)
            if power > 0.0:
                v2 = sum(map(mul, vx, vx)) + sum(map(mul, vz, vz))
                c = alpha * math.sqrt(v2 / f2) if f2 > 0.0 else 0.0
                a = 1.0 - alpha
                # a sphere moving against its own force stops (rattlers would otherwise bounce
                # in their cages for ever, the global power staying positive)
                vx = [0.0 if d < 0.0 else a * v + c * f for v, f, d in zip(vx, fx, dots)]
                vz = [0.0 if d < 0.0 else a * v + c * f for v, f, d in zip(vz, fz, dots)]
                n_positive += 1
                if n_positive > 5:
                    dt = min(1.1 * dt, dt_max)
                    alpha *= 0.99
            else:
                n_positive = 0
                dt *= 0.5
                alpha = alpha0
                vx = [0.0] * n
                vz = [0.0] * n
            self.x[:] = [p + dt * v for p, v in zip(self.x, vx)]
            self.z[:] = [p + dt * v for p, v in zip(self.z, vz)]
            if it % 10 == 0:
                self.maybe_rebuild()
            fx, fz = self.forces()
        return it, residual


def make_packing(count, seed, area_fraction, perturbation, tolerance, max_iterations,
                 velocity_rms, log):
    rng = random.Random(seed)
    radii = [1.0 + POLYDISPERSITY * (2.0 * rng.random() - 1.0) for _ in range(count)]
    area = sum(math.pi * a * a for a in radii) / area_fraction
    nx, nz = lattice_shape(count)
    sites, lx, lz, spacing = triangular_sites(nx, nz, area)
    shortest = 2.0 * (2.0 * (1.0 + POLYDISPERSITY) + MINIMISER_SKIN)
    if min(lx, lz) < shortest:  # the minimiser uses the minimum image convention
        raise SystemExit("make_packing.py: box %.3g R x %.3g R is too small (each side must be >= "
                         "%.3g R): use a larger --count" % (lx, lz, shortest))
    if len(sites) > count:  # no good factorisation of count: random vacancies
        keep = sorted(rng.sample(range(len(sites)), count))
        sites = [sites[k] for k in keep]
    # the spheres keep the lattice (row) order, which keeps neighbours close in memory here and
    # in the programs that read the packing
    x = [sx + perturbation * spacing * (2.0 * rng.random() - 1.0) for sx, _ in sites]
    z = [sz + perturbation * spacing * (2.0 * rng.random() - 1.0) for _, sz in sites]
    log("packing: %d spheres, lattice %d x %d (%d vacancies), box %.6g R x %.6g R, area fraction "
        "%.4f, lattice spacing %.4f R" % (count, nx, nz, nx * nz - count, lx, lz, area_fraction,
                                          spacing))
    minimiser = Minimiser(x, z, radii, lx, lz)
    iterations, residual = minimiser.run(tolerance, max_iterations, log)
    st = minimiser.stats
    # spheres with no contact at all (rattlers)
    touching = [0] * count
    for i, j, sx, sz, s, s2 in zip(*minimiser.pairs):
        ddx = x[j] - x[i] + sx
        ddz = z[j] - z[i] + sz
        if ddx * ddx + ddz * ddz < s2:
            touching[i] += 1
            touching[j] += 1
    rattlers = sum(1 for c in touching if c == 0)
    summary = dict(count=count, lx=lx, lz=lz, area_fraction=area_fraction,
                   contacts_per_sphere=2.0 * st["contacts"] / count,
                   overlap_mean=st["overlap_mean"], overlap_max=st["overlap_max"],
                   rattlers=rattlers, iterations=iterations, residual=residual)
    log("packing: %d FIRE iterations, %.3f contacts per sphere, %d spheres without contact, "
        "overlap mean %.3e R max %.3e R, rms force / mean contact force %.3e"
        % (iterations, summary["contacts_per_sphere"], rattlers, st["overlap_mean"],
           st["overlap_max"], residual))
    # velocities
    vx = [rng.gauss(0.0, 1.0) for _ in range(count)]
    vz = [rng.gauss(0.0, 1.0) for _ in range(count)]
    mass = [a ** 3 for a in radii]
    total = sum(mass)
    px = sum(m * v for m, v in zip(mass, vx)) / total
    pz = sum(m * v for m, v in zip(mass, vz)) / total
    vx = [v - px for v in vx]
    vz = [v - pz for v in vz]
    rms = math.sqrt(sum(a * a + b * b for a, b in zip(vx, vz)) / count)
    scale = velocity_rms / rms
    vx = [v * scale for v in vx]
    vz = [v * scale for v in vz]
    # SI, positions wrapped into [0, L)
    R = NOMINAL_RADIUS_M
    box_x, box_z = lx * R, lz * R

    def wrap(p, length):
        p %= length
        return 0.0 if p >= length else p

    rows = [(wrap(px_ * R, box_x), wrap(pz_ * R, box_z), a * R, u, w)
            for px_, pz_, a, u, w in zip(x, z, radii, vx, vz)]
    return box_x, box_z, rows, summary


def write_packing(path, box_x, box_z, rows):
    with open(path, "w") as out:
        out.write("# periodic box x_m=%.17g z_m=%.17g\n" % (box_x, box_z))
        out.write("x_m,z_m,radius_m,vx_m_s,vz_m_s\n")
        for row in rows:
            out.write("%.17g,%.17g,%.17g,%.17g,%.17g\n" % row)


def sphere_mass(radius):
    return 4.0 / 3.0 * math.pi * radius ** 3 * DENSITY_KG_M3


def write_lammps_data(path, box_x, box_z, rows, seed):
    """atom_style sphere: id type diameter density x y z; Velocities: id vx vy vz wx wy wz.
    The packing's z is LAMMPS's y (LAMMPS 2-D runs in x-y)."""
    total_mass = sum(sphere_mass(row[2]) for row in rows)
    with open(path, "w") as out:
        out.write("benderlab DEM comparison packing (make_packing.py --seed %d), %d spheres, "
                  "total 3-D mass %.17g kg\n\n" % (seed, len(rows), total_mass))
        out.write("%d atoms\n1 atom types\n\n" % len(rows))
        out.write("0 %.17g xlo xhi\n0 %.17g ylo yhi\n%.17g %.17g zlo zhi\n\n"
                  % (box_x, box_z, -2.0 * NOMINAL_RADIUS_M, 2.0 * NOMINAL_RADIUS_M))
        out.write("Atoms # sphere\n\n")
        for k, (x, z, radius, vx, vz) in enumerate(rows, start=1):
            # 3-D density: read_data sets mass = 4/3 pi r^3 density, also in 2-D
            out.write("%d 1 %.17g %.17g %.17g %.17g 0\n" % (k, 2.0 * radius, DENSITY_KG_M3, x, z))
        out.write("\nVelocities\n\n")
        for k, (x, z, radius, vx, vz) in enumerate(rows, start=1):
            out.write("%d %.17g %.17g 0 0 0 0\n" % (k, vx, vz))
    return total_mass


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--count", type=int, required=True, help="number of spheres N")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--output", required=True, help="packing file (benderlab format)")
    p.add_argument("--lammps-data", help="also write the packing as a LAMMPS data file")
    p.add_argument("--area-fraction", type=float, default=0.87)
    p.add_argument("--perturbation", type=float, default=0.05,
                   help="random lattice displacement, fraction of the spacing")
    p.add_argument("--tolerance", type=float, default=0.05,
                   help="stop when rms residual force < tolerance * mean contact force")
    p.add_argument("--max-iterations", type=int, default=4000)
    p.add_argument("--velocity-rms", type=float, default=1e-3, help="rms speed, m/s")
    p.add_argument("--quiet", action="store_true")
    a = p.parse_args(argv)
    if a.count < 2:
        p.error("--count must be at least 2")
    if not 0.0 < a.area_fraction < 0.9:
        p.error("--area-fraction must lie in (0, 0.9)")

    def log(msg):
        if not a.quiet:
            print(msg, file=sys.stderr, flush=True)

    box_x, box_z, rows, summary = make_packing(a.count, a.seed, a.area_fraction, a.perturbation,
                                               a.tolerance, a.max_iterations, a.velocity_rms, log)
    write_packing(a.output, box_x, box_z, rows)
    total_mass = sum(sphere_mass(row[2]) for row in rows)
    if a.lammps_data:
        write_lammps_data(a.lammps_data, box_x, box_z, rows, a.seed)
    # one machine-readable line on stdout
    print("packing count=%d box_x_m=%.17g box_z_m=%.17g total_mass_kg=%.17g "
          "contacts_per_sphere=%.4f overlap_mean_R=%.4e overlap_max_R=%.4e rattlers=%d"
          % (a.count, box_x, box_z, total_mass, summary["contacts_per_sphere"],
             summary["overlap_mean"], summary["overlap_max"], summary["rattlers"]))


if __name__ == "__main__":
    main()
