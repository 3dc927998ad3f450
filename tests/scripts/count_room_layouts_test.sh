#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# scripts/count-room-layouts.py on two hand-made homes in DomestiGraph's format. Home a: a bedroom,
# a hallway, a kitchen/living room (half a room of each), an "other" room and a toilet (a
# bathroom), all off the hallway, and a bedroom connected to itself; home b: two connected
# bedrooms. Rooms: 3 bedrooms, 1 bathroom, 1 hallway, .5 kitchen, .5 living room = 6 ("other" is
# left out). Connections: bathroom-hallway 1, bedroom-bedroom 1 (home b; home a's self-loop does
# not count), bedroom-hallway 1, hallway-kitchen .5, hallway-living_room .5 = 4.
set -euo pipefail
script="$1/scripts/count-room-layouts.py"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/dg/data/release_data"
cat >"$work/dg/data/release_data/a.yaml" <<'YAML'
rooms:
  room_1: {label: bedroom}
  room_2: {label: hallway}
  room_3: {label: kitchen/living room}
  room_4: {label: other}
  room_5: {label: toilet}
connections: [[1, 2], [2, 1], [2, 3], [3, 2], [2, 4], [5, 2], [2, 5], [1, 1]]
YAML
cat >"$work/dg/data/release_data/b.yaml" <<'YAML'
rooms:
  room_1: {label: bedroom}
  room_2: {label: bedroom}
connections: [[1, 2], [2, 1]]
YAML
out=$(/usr/bin/python3 "$script" "$work/dg")
echo "$out"
expected='# 2 homes, 6 rooms, 4 connections
counted_rooms:
  bedroom: 3.00
  bathroom: 1.00
  hallway: 1.00
  kitchen: 0.50
  living_room: 0.50
counted_connections:
  - [bathroom, hallway, 1.00]
  - [bedroom, bedroom, 1.00]
  - [bedroom, hallway, 1.00]
  - [hallway, kitchen, 0.50]
  - [hallway, living_room, 0.50]'
[ "$out" = "$expected" ] || { echo "unexpected output"; exit 1; }
# Bad input: exit 2 with the file and the room.
echo 'rooms: {room_1: {label: attic}}' >"$work/dg/data/release_data/c.yaml"
if /usr/bin/python3 "$script" "$work/dg" 2>"$work/err"; then echo "accepted an attic"; exit 1; else rc=$?; fi
[ "$rc" = 2 ]
grep -q "^error: .*c.yaml: rooms.room_1: unknown room label 'attic'" "$work/err"
echo 'rooms: {room_1: {label: bedroom}}
connections: [[1, 7]]' >"$work/dg/data/release_data/c.yaml"
if /usr/bin/python3 "$script" "$work/dg" 2>"$work/err"; then echo "accepted a connection to no room"; exit 1; fi
grep -q "^error: .*c.yaml: connections: \[1, 7\] is not a pair of listed rooms" "$work/err"
if /usr/bin/python3 "$script" "$work" 2>"$work/err"; then echo "accepted a directory without homes"; exit 1; fi
grep -q "not a DomestiGraph checkout" "$work/err"
echo "count-room-layouts: ok"
