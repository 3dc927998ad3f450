about: >-
  Room types and the connections between rooms, counted in the 50 annotated homes of DomestiGraph
  (F. Gallagher, L. Gallagher, M. Cognetti, J. B. McDonald, "A Dataset of Domestic Environment
  Room Adjacency Scene Graphs", IET Conference Proceedings 2024(10):335-338;
  github.com/robotvisionmu/DomestiGraph, MIT licence, commit 37a6237), whose room labels and
  room-to-room connections were drawn on HM3D-Semantics homes 00006-00258 (HM3D's train split;
  none of HM3D's val homes). Written by scripts/count-room-layouts.py from a checkout of that
  repository: `counted_rooms` is how many rooms of each type the 50 homes hold, and
  `counted_connections` how many connections (a doorway or an open passage) join a room of one
  type to a room of the other, [a, b] the same as [b, a]; a room labelled with k types counts 1/k
  for each. DomestiGraph's labels map to these types as: toilet -> bathroom, utility room ->
  laundry_room, outdoor area -> patio, the rest by name; "other" is left out. Types it does not
  label (nursery, family room, entryway, storage room, gym, office types) have no counts. Only
  these totals are kept here, not DomestiGraph's per-home data (which derives from HM3D-Semantics
  under Matterport's terms); not derived from any simulator data.

# 50 homes, 692 rooms, 655 connections
counted_rooms:
  bathroom: 156.50
  bedroom: 146.50
  hallway: 121.17
  living_room: 67.50
  kitchen: 46.33
  closet: 37.50
  patio: 28.00
  office: 27.83
  laundry_room: 24.00
  dining_room: 23.67
  garage: 13.00
counted_connections:
  - [bedroom, hallway, 119.83]
  - [bathroom, hallway, 76.67]
  - [hallway, living_room, 51.83]
  - [bathroom, bedroom, 51.00]
  - [hallway, hallway, 38.67]
  - [hallway, kitchen, 35.33]
  - [hallway, office, 26.50]
  - [kitchen, living_room, 22.42]
  - [dining_room, kitchen, 18.42]
  - [dining_room, hallway, 16.83]
  - [hallway, laundry_room, 15.17]
  - [bedroom, closet, 15.00]
  - [bedroom, living_room, 14.67]
  - [bathroom, closet, 12.50]
  - [bathroom, bathroom, 11.00]
  - [closet, hallway, 10.50]
  - [dining_room, living_room, 8.50]
  - [living_room, patio, 8.33]
  - [bathroom, living_room, 7.67]
  - [garage, hallway, 7.33]
  - [bedroom, patio, 7.00]
  - [bedroom, bedroom, 6.50]
  - [bathroom, kitchen, 6.33]
  - [kitchen, patio, 5.50]
  - [hallway, patio, 5.00]
  - [kitchen, laundry_room, 4.83]
  - [bedroom, kitchen, 4.83]
  - [dining_room, patio, 4.33]
  - [laundry_room, living_room, 3.92]
  - [closet, kitchen, 3.00]
  - [closet, office, 3.00]
  - [bedroom, dining_room, 2.83]
  - [garage, kitchen, 2.83]
  - [closet, living_room, 2.50]
  - [living_room, living_room, 2.50]
  - [bathroom, dining_room, 2.33]
  - [garage, garage, 2.00]
  - [garage, living_room, 1.83]
  - [bathroom, patio, 1.50]
  - [kitchen, kitchen, 1.50]
  - [bedroom, office, 1.33]
  - [living_room, office, 1.33]
  - [bathroom, laundry_room, 1.00]
  - [bathroom, office, 1.00]
  - [bedroom, garage, 1.00]
  - [bedroom, laundry_room, 1.00]
  - [closet, dining_room, 1.00]
  - [garage, laundry_room, 1.00]
  - [laundry_room, laundry_room, 1.00]
  - [patio, patio, 1.00]
  - [kitchen, office, 0.67]
  - [dining_room, laundry_room, 0.58]
  - [laundry_room, office, 0.50]
  - [office, patio, 0.33]
