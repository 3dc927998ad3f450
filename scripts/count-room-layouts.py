#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Counts room types and the connections between them in annotated homes (DomestiGraph's format)
and prints them as the knowledge base's `counted_rooms` and `counted_connections` (docs/reasoning.md).

usage: count-room-layouts.py DOMESTIGRAPH_CHECKOUT > data/knowledge/layouts.yaml

DomestiGraph (github.com/robotvisionmu/DomestiGraph, MIT licence) labels the rooms of 50
HM3D-Semantics homes and lists which rooms connect. Each home is one YAML file under
data/release_data/ with `rooms: {room_<i>: {label: ...}}` and `connections: [[i, j], ...]` (each
connection listed in both directions). A compound label ("kitchen/living room") counts as a share
of 1/k of a room for each of its k types, and a connection between compound rooms likewise; the
labels "other" and unknown ones are left out. Self-loops and repeated connections count once.
"""
import collections
import pathlib
import sys

import yaml

# DomestiGraph's room labels -> the knowledge base's room types (data/knowledge/rooms.yaml).
ROOM_TYPES = {
    "bedroom": "bedroom",
    "bathroom": "bathroom",
    "toilet": "bathroom",
    "hallway": "hallway",
    "living room": "living_room",
    "kitchen": "kitchen",
    "dining room": "dining_room",
    "office": "office",
    "closet": "closet",
    "utility room": "laundry_room",
    "garage": "garage",
    "outdoor area": "patio",
}
IGNORED = {"other"}


def fail(where, what):
    print(f"error: {where}: {what}", file=sys.stderr)
    sys.exit(2)


def room_types(label, where):
    parts = [p.strip() for p in str(label).split("/")]
    unknown = [p for p in parts if p not in ROOM_TYPES and p not in IGNORED]
    if unknown:
        fail(where, f"unknown room label {unknown[0]!r} (known: {', '.join(sorted(ROOM_TYPES))}, other)")
    return [ROOM_TYPES[p] for p in parts if p in ROOM_TYPES]


def count_home(path, rooms, connections):
    try:
        home = yaml.safe_load(path.read_text())
    except (OSError, yaml.YAMLError) as e:
        fail(path, f"cannot read: {e}")
    if not isinstance(home, dict) or not isinstance(home.get("rooms"), dict):
        fail(path, "expected a mapping with `rooms` and `connections`")
    types = {}
    for key, room in home["rooms"].items():
        try:
            index = int(str(key).removeprefix("room_"))
        except ValueError:
            fail(f"{path}: rooms.{key}", "expected a key room_<number>")
        if not isinstance(room, dict) or "label" not in room:
            fail(f"{path}: rooms.{key}", "missing `label`")
        types[index] = room_types(room["label"], f"{path}: rooms.{key}")
        for t in types[index]:
            rooms[t] += 1 / len(types[index])
    edges = set()
    for pair in home.get("connections") or []:
        if not isinstance(pair, list) or len(pair) != 2 or any(i not in types for i in pair):
            fail(f"{path}: connections", f"{pair!r} is not a pair of listed rooms")
        if pair[0] != pair[1]:
            edges.add(tuple(sorted(pair)))
    for i, j in edges:
        if not types[i] or not types[j]:
            continue
        share = 1 / (len(types[i]) * len(types[j]))
        for a in types[i]:
            for b in types[j]:
                connections[tuple(sorted((a, b)))] += share


def main(argv):
    if len(argv) != 2 or argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if len(argv) == 2 else 2
    homes = sorted(pathlib.Path(argv[1], "data", "release_data").glob("*.yaml"))
    if not homes:
        fail(argv[1], "no data/release_data/*.yaml: not a DomestiGraph checkout")
    rooms, connections = collections.Counter(), collections.Counter()
    for path in homes:
        count_home(path, rooms, connections)
    print(f"# {len(homes)} homes, {sum(rooms.values()):.0f} rooms, {sum(connections.values()):.0f} connections")
    print("counted_rooms:")
    for t, n in sorted(rooms.items(), key=lambda kv: (-kv[1], kv[0])):
        print(f"  {t}: {n:.2f}")
    print("counted_connections:")
    for (a, b), n in sorted(connections.items(), key=lambda kv: (-kv[1], kv[0])):
        print(f"  - [{a}, {b}, {n:.2f}]")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
