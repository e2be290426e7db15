name: broken
map: |
  #####
  E...X
  #CC##
colour: blue
stations:
  - {name: charge, kind: charging, symbol: C, capacity: 3, gate: [1, 1], exit: [2, 1]}
