types:
  rover: {motion: grid, durations: {move: 2, wait: 1}, sensor: {range: 2, fov_deg: 360}}
  scout:
    motion: turtlebot
    durations: {forward: 1, rotate: 2}
    costs: {move: 0.5, rotate: 0.1, wait: 0}
robots:
  - {x: 0, y: 0, type: rover}
  - {x: 15, y: 15, heading: W, type: scout}
