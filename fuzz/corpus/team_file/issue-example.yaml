types:
  fast: {motion: turtlebot, durations: {forward: 1, rotate: 1, wait: 1},
         sensor: {range: 4, fov_deg: 90}}
  slow: {motion: turtlebot, durations: {forward: 2, rotate: 1, wait: 1}}
  rover: {motion: grid, durations: {move: 1, wait: 1}}
robots:
  - {x: 3, y: 4, heading: S, type: fast}
  - {x: 9, y: 4, type: rover, colour: blue}
