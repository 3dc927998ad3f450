about: >-
  Room types of the SSR-ZSON commonsense knowledge base. Written by hand by the SSR-ZSON
  developers from common knowledge of homes and offices, 2026; not derived from any simulator data.
  Every object distribution in objects_*.yaml is over exactly these names.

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
