about: >-
  Room types of the SSR-ZSON commonsense knowledge base. Written by hand by the SSR-ZSON
  developers from common knowledge of homes and offices, 2026; not derived from any simulator data.
  Every object distribution in objects_*.yaml is over exactly these names. `adjacency` says how
  often one room type opens onto another (through a door or an open plan), from the same common
  knowledge of floor plans: 1 = almost always (kitchen-dining room), 0.3 = sometimes; not listed =
  rarely. Symmetric. `areas` gives, for the room types public room-size guides list, the floor
  area of a small and of a large room of that type (m², converted from the guides' feet; read here
  as about the 10th and 90th percentile): from dailycivil.com/standard-room-sizes-1 (foyer,
  powder room, living, dining, family room, kitchen), homenish.com/standard-room-sizes (bedroom,
  master bedroom and bathroom, walk-in closet) and felttheater.com "Standard Room Sizes:
  Guidelines and Requirements for Residential Spaces" (home office); types the guides give no
  area for (a hallway is given a width, not an area) have none.

rooms:
  bedroom: sleeping room of a home or hotel
  bathroom: room with toilet, sink and bath or shower (also office restrooms)
  kitchen: cooking room, including office kitchenettes
  dining_room: room or area for eating at a table
  living_room: main sitting room of a home
  family_room: informal TV / play / media room
  office: study or workplace with desks and computers
  meeting_room: conference room of an office
  hallway: corridor connecting rooms
  entryway: front-door area, foyer, mudroom
  laundry_room: washing and ironing, utility room
  closet: walk-in closet or dressing room
  storage_room: store room, pantry-like storage, basement storage
  garage: car and tool space
  gym: home or office fitness room
  nursery: baby or small child's room
  patio: balcony, terrace, porch, deck
  lobby: reception or waiting area of a building

adjacency:
  - [kitchen, dining_room, 1.0]
  - [kitchen, living_room, 0.6]
  - [kitchen, hallway, 0.5]
  - [kitchen, laundry_room, 0.4]
  - [kitchen, storage_room, 0.4]
  - [kitchen, patio, 0.3]
  - [kitchen, family_room, 0.5]
  - [dining_room, living_room, 0.8]
  - [dining_room, hallway, 0.4]
  - [dining_room, patio, 0.3]
  - [living_room, hallway, 0.7]
  - [living_room, entryway, 0.7]
  - [living_room, family_room, 0.5]
  - [living_room, patio, 0.5]
  - [living_room, office, 0.3]
  - [living_room, bathroom, 0.2]
  - [hallway, bedroom, 0.9]
  - [hallway, bathroom, 0.8]
  - [hallway, office, 0.6]
  - [hallway, entryway, 0.7]
  - [hallway, closet, 0.5]
  - [hallway, laundry_room, 0.5]
  - [hallway, storage_room, 0.4]
  - [hallway, nursery, 0.6]
  - [hallway, family_room, 0.4]
  - [hallway, gym, 0.3]
  - [hallway, meeting_room, 0.5]
  - [hallway, lobby, 0.5]
  - [hallway, garage, 0.3]
  - [bedroom, bathroom, 0.6]
  - [bedroom, closet, 0.7]
  - [bedroom, nursery, 0.3]
  - [bedroom, patio, 0.2]
  - [entryway, garage, 0.3]
  - [entryway, closet, 0.5]
  - [entryway, lobby, 0.3]
  - [laundry_room, garage, 0.4]
  - [laundry_room, bathroom, 0.3]
  - [garage, storage_room, 0.5]
  - [garage, gym, 0.3]
  - [office, meeting_room, 0.6]
  - [office, lobby, 0.4]
  - [meeting_room, lobby, 0.5]
  - [lobby, bathroom, 0.4]
  - [gym, bathroom, 0.3]

areas:
  bathroom: [1.5, 14.9]      # powder room 4 x 4 ft to master bathroom 10 x 16 ft
  bedroom: [9.3, 35.7]       # bedroom 10 x 10 ft to master bedroom 16 x 24 ft
  kitchen: [4.6, 22.3]       # 5 x 10 ft to 12 x 20 ft
  dining_room: [11.1, 23.4]  # 10 x 12 ft to 14 x 18 ft
  living_room: [20.1, 57.2]  # 12 x 18 ft to 22 x 28 ft
  family_room: [17.8, 35.7]  # 12 x 16 ft to 16 x 24 ft
  entryway: [3.3, 11.1]      # foyer 6 x 6 ft to 8 x 15 ft
  closet: [2.2, 4.5]         # walk-in closet 4 x 6 ft to 6 x 8 ft
  office: [9.3, 18.6]        # home office 100 to 200 sq ft
