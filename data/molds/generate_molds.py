#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Writes Ladle's sample molds as ASCII STL (units: mm), stdlib only.

seed_mold.stl  the seed paper's water-analog mold as reconstructed in
               docs/seed-mold.md: cavity x[-50,50] y[0,260], gate channel x[-5,5]
               y[-20,0], the solid reversed-T obstacle (bar x[-25,25] y[54,64], stem x[-5,5]
               y[64,94]) as an inner shell, extruded z in [0,10].
casting_3d.stl a flat plate casting 120 x 80 x 20 mm fed at its side, low down, by a runner
               x[-30,0] y[30,50] z[0,10], with a vertical sprue x[-30,-14] y[32,48] rising to
               z = 100 (the pour gate is the sprue's top).
still_water_tank.stl  the still-water validation tank, x[0,100] y[0,120] z[0,40].
inverted_cup_tank.stl the inverted-cup tank of docs/validation.md (air held under water):
               x[0,160] y[0,170] z[0,20] less a cup hanging from the left wall, its roof
               x[0,92] y[120,132] and its lip x[80,92] y[60,132]; the cup holds x[0,80]
               y[60,120] and opens downwards. The cup's walls are 12 mm thick: thicker than
               the Type II ghosts' depth 2h at dx = 3 mm (7.8 mm), so that the ghosts of one
               face do not reach the fluid beyond the other.
dam_break_tank.stl    the Martin & Moyce (1952) dam-break tank for a = 57.15 mm: 6a long,
               2.5a high, a deep (x[0,342.9] y[0,142.875] z[0,57.15]).
impact_tank_2d.stl    the 2D impact tank of docs/validation.md (issue 16): 4L long and 2.7L
               high for L = 50 mm, a column L x 2L, so that the front strikes the far wall and
               runs up into the ceiling's corner (x[0,200] y[0,135] z[0,20]).
obstacle_tank_3d.stl  the SPHERIC benchmark 2 tank (MARIN's dam break with a box, Kleefsman
               et al. 2005, J. Comput. Phys. 206, 363; in the layout of PySPH's example) at 1:10:
               x[0,322] y[0,100] z[0,100], less the box x[242,258] y[30,70] z[0,16.1].

fluidity_channel.stl  a head-fed fluidity channel (issue 20): a straight strip 8 mm thick and
               800 mm long, x[0,800] y[0,8] z[0,10], that leaves the foot of a reservoir
               x[-60,0] y[0,130] (docs/validation.md section 8).

They are unions (minus holes) of axis-aligned boxes, triangulated on the one grid made of every
box's bounds: every boundary face of a grid cell becomes two triangles, so coplanar faces share
their edges exactly (no T-junctions) and the surface is closed and manifold. Normals point out
of the cavity, into the mold (on the obstacle: into the obstacle).
"""
import os


def boxes_surface(add, subtract):
    """Triangles (as vertex triples) bounding the union of `add` minus the union of `subtract`."""
    lines = [sorted({b[0][a] for b in add + subtract} | {b[1][a] for b in add + subtract}) for a in range(3)]

    def inside(c):
        centre = [0.5 * (lines[a][c[a]] + lines[a][c[a] + 1]) for a in range(3)]
        def within(b):
            return all(b[0][a] < centre[a] < b[1][a] for a in range(3))
        return any(within(b) for b in add) and not any(within(b) for b in subtract)

    n = [len(lines[a]) - 1 for a in range(3)]
    cavity = {(i, j, k) for i in range(n[0]) for j in range(n[1]) for k in range(n[2]) if inside((i, j, k))}
    triangles = []
    for (i, j, k) in sorted(cavity):
        c = (i, j, k)
        for axis in range(3):
            for side in (0, 1):
                nb = list(c)
                nb[axis] += 1 if side else -1
                if tuple(nb) in cavity:
                    continue
                # The face of cell c on this side: a rectangle in the two other axes.
                u, v = [a for a in range(3) if a != axis]
                fixed = lines[axis][c[axis] + side]
                corners = []
                for du, dv in ((0, 0), (1, 0), (1, 1), (0, 1)):
                    p = [0.0, 0.0, 0.0]
                    p[axis] = fixed
                    p[u] = lines[u][c[u] + du]
                    p[v] = lines[v][c[v] + dv]
                    corners.append(tuple(p))
                outward = [0, 0, 0]
                outward[axis] = 1 if side else -1
                for tri in ((corners[0], corners[1], corners[2]), (corners[0], corners[2], corners[3])):
                    if dot(normal(tri), outward) < 0:
                        tri = (tri[0], tri[2], tri[1])
                    triangles.append(tri)
    return triangles


def normal(t):
    a, b, c = t
    e1 = [b[q] - a[q] for q in range(3)]
    e2 = [c[q] - a[q] for q in range(3)]
    return [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def write_ascii_stl(path, name, triangles):
    with open(path, "w", newline="\n") as f:
        f.write(f"solid {name}\n")
        for t in triangles:
            nx, ny, nz = normal(t)
            length = (nx * nx + ny * ny + nz * nz) ** 0.5
            f.write(f"  facet normal {nx / length:g} {ny / length:g} {nz / length:g}\n    outer loop\n")
            for p in t:
                f.write(f"      vertex {p[0]:g} {p[1]:g} {p[2]:g}\n")
            f.write("    endloop\n  endfacet\n")
        f.write(f"endsolid {name}\n")


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    seed = boxes_surface(
        add=[((-50, 0, 0), (50, 260, 10)), ((-5, -20, 0), (5, 0, 10))],
        subtract=[((-25, 54, 0), (25, 64, 10)), ((-5, 64, 0), (5, 94, 10))])
    write_ascii_stl(os.path.join(here, "seed_mold.stl"), "seed_mold", seed)
    casting = boxes_surface(
        add=[((0, 0, 0), (120, 80, 20)), ((-30, 30, 0), (0, 50, 10)), ((-30, 32, 0), (-14, 48, 100))],
        subtract=[])
    write_ascii_stl(os.path.join(here, "casting_3d.stl"), "casting_3d", casting)
    tank = boxes_surface(add=[((0, 0, 0), (100, 120, 40))], subtract=[])
    write_ascii_stl(os.path.join(here, "still_water_tank.stl"), "still_water_tank", tank)
    cup = boxes_surface(add=[((0, 0, 0), (160, 170, 20))],
                        subtract=[((0, 120, 0), (92, 132, 20)), ((80, 60, 0), (92, 120, 20))])
    write_ascii_stl(os.path.join(here, "inverted_cup_tank.stl"), "inverted_cup_tank", cup)
    dam = boxes_surface(add=[((0, 0, 0), (342.9, 142.875, 57.15))], subtract=[])
    write_ascii_stl(os.path.join(here, "dam_break_tank.stl"), "dam_break_tank", dam)
    impact = boxes_surface(add=[((0, 0, 0), (200, 135, 20))], subtract=[])
    write_ascii_stl(os.path.join(here, "impact_tank_2d.stl"), "impact_tank_2d", impact)
    obstacle = boxes_surface(add=[((0, 0, 0), (322, 100, 100))], subtract=[((242, 30, 0), (258, 70, 16.1))])
    write_ascii_stl(os.path.join(here, "obstacle_tank_3d.stl"), "obstacle_tank_3d", obstacle)
    channel = boxes_surface(add=[((0, 0, 0), (800, 8, 10)), ((-60, 0, 0), (0, 130, 10))], subtract=[])
    write_ascii_stl(os.path.join(here, "fluidity_channel.stl"), "fluidity_channel", channel)
    print(f"seed_mold.stl: {len(seed)} triangles; casting_3d.stl: {len(casting)} triangles; "
          f"tanks: {len(tank)}, {len(cup)}, {len(dam)}, {len(impact)}, {len(obstacle)} triangles")


if __name__ == "__main__":
    main()
