#!/usr/bin/env python3
"""Writes the held-out workspaces of docs/benchmarks.md as MovingAI maps.

Kinds the defaults were not chosen on: caves (cellular automaton), orchards
(rows of trees), spirals (nested walls with one gap each), rooms (a grid of
walls with one door a side) and dense random obstacles (25 %), each at
32 x 32 and 64 x 64. Deterministic: the same files on every machine.

    make_maps.py OUT_DIR
"""
import random
import sys
from pathlib import Path


def cave(n, rng):
    grid = [[rng.random() < 0.42 for _ in range(n)] for _ in range(n)]
    for _ in range(4):
        def walls_around(x, y):
            return sum(1 for dy in (-1, 0, 1) for dx in (-1, 0, 1)
                       if (dx or dy) and (not (0 <= x + dx < n and 0 <= y + dy < n)
                                          or grid[y + dy][x + dx]))
        grid = [[walls_around(x, y) >= 5 for x in range(n)] for y in range(n)]
    return grid


def orchard(n, rng):
    grid = [[False] * n for _ in range(n)]
    for y in range(2, n - 1, 3):
        for x in range(2, n - 1, 3):
            grid[y][x] = rng.random() < 0.85
    return grid


def spiral(n, _rng):
    grid = [[False] * n for _ in range(n)]
    for ring, d in enumerate(range(3, n // 2 - 1, 4)):
        lo, hi = d, n - 1 - d
        for i in range(lo, hi + 1):
            grid[lo][i] = grid[hi][i] = grid[i][lo] = grid[i][hi] = True
        mid = (lo + hi) // 2
        for i in (mid, mid + 1):  # the gap turns a side further each ring
            cell = [(i, lo), (hi, i), (i, hi), (lo, i)][ring % 4]
            grid[cell[1]][cell[0]] = False
    return grid


def rooms(n, rng):
    side = 6 if n <= 32 else 10
    grid = [[False] * n for _ in range(n)]
    for w in range(side, n, side):
        for i in range(n):
            grid[w][i] = grid[i][w] = True
    for w in range(side, n, side):
        for start in range(0, n, side):
            door = start + rng.randrange(1, side - 1)
            if door < n:
                grid[w][door] = False
                grid[door][w] = False
    return grid


def dense(n, rng):
    return [[rng.random() < 0.25 for _ in range(n)] for _ in range(n)]


def write(path, grid):
    with open(path, "w", encoding="ascii") as f:
        f.write(f"type octile\nheight {len(grid)}\nwidth {len(grid[0])}\nmap\n")
        for row in grid:
            f.write("".join("@" if cell else "." for cell in row) + "\n")


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: make_maps.py OUT_DIR")
    out = Path(sys.argv[1])
    out.mkdir(parents=True, exist_ok=True)
    for kind in (cave, orchard, spiral, rooms, dense):
        for n in (32, 64):
            write(out / f"{kind.__name__}-{n}.map", kind(n, random.Random(n)))


if __name__ == "__main__":
    main()
