#!/usr/bin/env python3
"""phi, rattler-free z and eta of a LAMMPS packing, from compress.in's two final dumps.

usage: packing_from_dump.py DIR        (DIR/final.dump and DIR/contacts.dump; prints one JSON line)

SPEC §3's definitions, as softpack computes them: rattlers are removed repeatedly while a disc
has fewer than two contacts (a wall contact counts as one: a walled box's dump says "ff"), z is
the mean number of contacts of the rest (wall contacts included), eta = N_r/N, phi = sum(pi r^2)/(lx ly). A contact is a
pair of the final state that overlaps (dist < r_i + r_j): at rest every such pair carries force.
stdlib only.
"""
import json
import math
import os
import sys


def read_items(path):
    """The ITEM: sections of a LAMMPS dump file (one snapshot) as {name: [lines]}."""
    items, name = {}, None
    with open(path) as f:
        for line in f:
            if line.startswith("ITEM:"):
                name = line[5:].strip()
                items[name] = []
            elif name is not None:
                items[name].append(line.split())
    return items


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    d = sys.argv[1]
    atoms = read_items(os.path.join(d, "final.dump"))
    box_key = next(k for k in atoms if k.startswith("BOX BOUNDS"))
    (xlo, xhi), (ylo, yhi) = [tuple(map(float, b[:2])) for b in atoms[box_key][:2]]
    walled = "ff" in box_key.split()[2:4]  # "BOX BOUNDS ff ff pp": compress.in's walls at the box faces
    atom_key = next(k for k in atoms if k.startswith("ATOMS"))
    cols = atom_key.split()[1:]
    radius, walls = {}, {}
    for row in atoms[atom_key]:
        r = dict(zip(cols, row))
        i, x, y, rad = int(r["id"]), float(r["x"]), float(r["y"]), float(r["radius"])
        radius[i] = rad
        # a wall contact (walls.in: a disc overlapping a face) counts as one contact
        walls[i] = sum(rad > gap for gap in (x - xlo, xhi - x, y - ylo, yhi - y)) if walled else 0
    contacts = read_items(os.path.join(d, "contacts.dump"))
    ent_key = next(k for k in contacts if k.startswith("ENTRIES"))
    neighbours = {i: set() for i in radius}
    for row in contacts[ent_key]:
        i, j, dist = int(float(row[0])), int(float(row[1])), float(row[2])
        if i != j and dist < radius[i] + radius[j]:
            neighbours[i].add(j)
            neighbours[j].add(i)
    alive = set(radius)
    while True:
        drop = {i for i in alive if len(neighbours[i] & alive) + walls[i] < 2}
        if not drop:
            break
        alive -= drop
    # z: contacts per non-rattler, a wall contact counted once for its disc
    n_contacts = sum(len(neighbours[i] & alive) for i in alive) / 2 + sum(walls[i] for i in alive) / 2
    area = (xhi - xlo) * (yhi - ylo)
    out = {"N": len(radius), "phi": sum(math.pi * r * r for r in radius.values()) / area,
           "z": 2 * n_contacts / len(alive) if alive else None, "eta": 1 - len(alive) / len(radius),
           "n_rattlers": len(radius) - len(alive), "lx": xhi - xlo, "ly": yhi - ylo}
    print(json.dumps(out))


if __name__ == "__main__":
    main()
