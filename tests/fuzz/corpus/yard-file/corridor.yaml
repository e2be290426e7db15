name: corridor
map: |
  ############
  #CC#II#WW###
  E..........X
  #.########.#
  #..........#
  #LL#PP#DD###
  ############
stations:
  - {name: charge-1, kind: charging, symbol: C, capacity: 2, gate: [1, 2], exit: [2, 2]}
  - {name: inspect, kind: inspection, symbol: I, capacity: 2, gate: [4, 2], exit: [5, 2]}
  - {name: wash, kind: cleaning, symbol: W, capacity: 2, gate: [7, 2], exit: [8, 2]}
  - {name: load, kind: loading, symbol: L, capacity: 2, gate: [1, 4], exit: [2, 4]}
  - {name: park, kind: parking, symbol: P, capacity: 2, gate: [4, 4], exit: [5, 4]}
  - {name: charge-2, kind: charging, symbol: D, capacity: 2, gate: [7, 4], exit: [8, 4]}
