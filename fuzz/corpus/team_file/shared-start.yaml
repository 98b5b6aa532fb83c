types: {a: {motion: grid}}
robots: [{x: 1, y: 1, type: a}, {x: 1, y: 1, type: a}]
