types:
  tb: {motion: turtlebot, costs: {move: 0.2, rotate: 0.4, wait: 0.0}}
  rover: {motion: grid, durations: {move: 2}}
robots:
  - {x: 1, y: 1, heading: E, type: tb}
  - {x: 6, y: 1, type: rover}
