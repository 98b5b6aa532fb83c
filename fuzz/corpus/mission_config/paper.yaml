lmin: 2
rho_cluster: 4
weights: {U: 0.5, V: 0.1, C: 0.5}
sensor: {range: 4, fov_deg: 90}
planner: bnb
guidance: paper
costs: {move: 0.2, rotate: 0.2, wait: 0.0}
max_cluster_robots: 8
