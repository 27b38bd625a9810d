"""Shared by the map generator scripts: a grid sketch with rectangles, a connectivity check and
an atomic writer of the text map format (docs/map-formats.md). Standard library only."""

import sys
from collections import deque
from pathlib import Path


class Sketch:
    """grid[y][x], y = 0 is the BOTTOM row (world frame); True = obstacle."""

    def __init__(self, width, height):
        self.w, self.h = width, height
        self.grid = [[False] * width for _ in range(height)]

    def block(self, x0, x1, y0, y1, value=True):
        """Sets the inclusive cell rectangle [x0, x1] x [y0, y1]."""
        for y in range(y0, y1 + 1):
            for x in range(x0, x1 + 1):
                self.grid[y][x] = value

    def clear(self, x0, x1, y0, y1):
        self.block(x0, x1, y0, y1, value=False)

    def frame(self, thickness=1):
        t = thickness - 1
        self.block(0, self.w - 1, 0, t)
        self.block(0, self.w - 1, self.h - 1 - t, self.h - 1)
        self.block(0, t, 0, self.h - 1)
        self.block(self.w - 1 - t, self.w - 1, 0, self.h - 1)

    def free_components(self):
        """Number of 4-connected components of free cells."""
        seen = [[False] * self.w for _ in range(self.h)]
        count = 0
        for sy in range(self.h):
            for sx in range(self.w):
                if self.grid[sy][sx] or seen[sy][sx]:
                    continue
                count += 1
                seen[sy][sx] = True
                queue = deque([(sx, sy)])
                while queue:
                    x, y = queue.popleft()
                    for nx, ny in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
                        if 0 <= nx < self.w and 0 <= ny < self.h and not self.grid[ny][nx] and not seen[ny][nx]:
                            seen[ny][nx] = True
                            queue.append((nx, ny))
        return count

    def write(self, default_name, comments, resolution, tool):
        """Checks that free space is one piece and writes the text map (argv[1] or data/maps/NAME)."""
        components = self.free_components()
        if components != 1:
            sys.exit(f"{tool}: free space has {components} components, expected 1")
        out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parent.parent / "data/maps" / default_name
        lines = [f"; {c}" for c in comments] + [f"resolution: {resolution}", "origin: 0 0"]
        for y in range(self.h - 1, -1, -1):  # text rows are written top row first
            lines.append("".join("#" if c else "." for c in self.grid[y]))
        tmp = out.with_name("." + out.name + ".tmp")
        tmp.write_text("\n".join(lines) + "\n", encoding="ascii")
        tmp.replace(out)  # atomic, like every other file the project writes
        return out
