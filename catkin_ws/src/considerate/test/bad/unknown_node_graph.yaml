nodes:
  - {id: 0, name: office, x: 1.9, y: 9.6}
  - {id: 1, name: bedroom, x: 4.4, y: 9.9}
edges:
  - {from: 0, to: 1, length: 6.17}
  - {from: 1, to: 9, length: 3.0}
