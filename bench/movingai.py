"""MovingAI maps for the bench scripts, with the standard library only (the
judge runs under a Python without numpy)."""
from pathlib import Path


def read_map(path):
    """The free cells of a MovingAI map (`.` and `G`), as rows of booleans:
    rows[y][x]."""
    lines = Path(path).read_text().split("\n")
    header = {line.split()[0]: line.split()[1:] for line in lines[:4] if line.split()}
    height, width = int(header["height"][0]), int(header["width"][0])
    start = next(i for i, line in enumerate(lines) if line.strip() == "map") + 1
    return [[lines[start + y][x] in ".G" for x in range(width)] for y in range(height)]


def free_cells(path):
    """The free cells of a MovingAI map as (x, y), row by row."""
    return [(x, y) for y, row in enumerate(read_map(path)) for x, is_free in enumerate(row)
            if is_free]
