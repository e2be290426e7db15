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
  - {[8, 2]}
  - {name: load, kind: loading, symbol: L, capacity: 2, gate: [1, 4], exit: [2, 4]}
  - {name: park, kind: parking, symbol: P, capacity: 2, gate: [4, 4], exit: [5, 4]}
  - {name: charge-2, kind: charging, symbol: D, capacity: 2, gate: [7, 4], exit: [8, 4]}
