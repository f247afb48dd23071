#!/usr/bin/env python3
"""Draws docs/images/row-pairing.svg, the figure of docs/row-pairing.md.

A small field of six rows, 3.6 m apart, with a staggered north edge and one short row, surveyed
"south edge west to east, then north edge east to west" and named only by number (q1..q12), so
that only the geometry pairs them. Left: the anchors as listed, the two chains of the anchors'
minimum spanning tree and its longest link (cut: the two headland edges). Right: the rows found,
numbered across the field from the outer row nearest the first anchor, each drawn from its start
(on the headland of row 1's start) to its end.

The spanning tree is computed here the same way core/field/row_pairing.cpp does (Prim), so the
picture shows what the code does. No dependencies: run `python3 docs/generate-row-pairing-figure.py`.
"""

import math
import pathlib

SPACING = 3.6
ROWS = 6
south = [(k * SPACING, 0.0) for k in range(ROWS)]
north = [(k * SPACING + 0.3, 20.0 + 1.2 * k - (6.0 if k == 3 else 0.0)) for k in range(ROWS)]
# Surveyed along the south edge, then back along the north edge.
anchors = south + list(reversed(north))
names = [f"q{i + 1}" for i in range(len(anchors))]


def dist(a, b):
    return math.hypot(a[0] - b[0], a[1] - b[1])


def prim(points):
    n = len(points)
    best = [math.inf] * n
    parent = [-1] * n
    done = [False] * n
    best[0] = 0.0
    edges = []
    for _ in range(n):
        u = min((i for i in range(n) if not done[i]), key=lambda i: best[i])
        done[u] = True
        if parent[u] >= 0:
            edges.append((parent[u], u, best[u]))
        for v in range(n):
            if not done[v] and dist(points[u], points[v]) < best[v]:
                best[v] = dist(points[u], points[v])
                parent[v] = u
    return edges


edges = prim(anchors)
bridge = max(edges, key=lambda e: e[2])
# The two edges: the components without the bridge.
adj = {i: set() for i in range(len(anchors))}
for a, b, _ in edges:
    if (a, b) != bridge[:2]:
        adj[a].add(b)
        adj[b].add(a)
side = {0}
stack = [0]
while stack:
    for v in adj[stack.pop()]:
        if v not in side:
            side.add(v)
            stack.append(v)
edge_a = [i for i in range(len(anchors)) if i in side]
edge_b = [i for i in range(len(anchors)) if i not in side]


def centroid(ids):
    return (sum(anchors[i][0] for i in ids) / len(ids), sum(anchors[i][1] for i in ids) / len(ids))


ca, cb = centroid(edge_a), centroid(edge_b)
along = (cb[0] - ca[0], cb[1] - ca[1])
across = (-along[1], along[0])
key = lambda i: across[0] * anchors[i][0] + across[1] * anchors[i][1]
edge_a.sort(key=key)
edge_b.sort(key=key)
rows = list(zip(edge_a, edge_b))
# Row 1: the outer row nearest the first anchor; its start is its end nearest to it.
first = anchors[0]
if min(dist(first, anchors[i]) for i in rows[-1]) < min(dist(first, anchors[i]) for i in rows[0]):
    rows.reverse()
s1, e1 = rows[0]
if dist(anchors[e1], first) < dist(anchors[s1], first):
    rows[0] = (e1, s1)
d1 = (anchors[rows[0][1]][0] - anchors[rows[0][0]][0], anchors[rows[0][1]][1] - anchors[rows[0][0]][1])
for k in range(1, len(rows)):
    s, e = rows[k]
    d = (anchors[e][0] - anchors[s][0], anchors[e][1] - anchors[s][1])
    if d[0] * d1[0] + d[1] * d1[1] < 0:
        rows[k] = (e, s)

# --- drawing ---------------------------------------------------------------------------------
SCALE = 9.0  # px per m
PANEL_W, PANEL_H = 400, 340
MARGIN_X, MARGIN_Y = 70, 62
BLUE, ORANGE, GREY, BLACK, RED = "#0072B2", "#E69F00", "#999999", "#000000", "#D55E00"


def px(p, panel):
    return (panel * PANEL_W + MARGIN_X + p[0] * SCALE, PANEL_H - MARGIN_Y - p[1] * SCALE)


out = [
    f'<svg xmlns="http://www.w3.org/2000/svg" width="{2 * PANEL_W}" height="{PANEL_H + 20}" '
    f'viewBox="0 0 {2 * PANEL_W} {PANEL_H + 20}" font-family="sans-serif" font-size="11">',
    "<defs><marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" markerWidth=\"7\" markerHeight=\"7\" "
    f"orient=\"auto-start-reverse\"><path d=\"M 0 0 L 10 5 L 0 10 z\" fill=\"{BLUE}\"/></marker></defs>",
    f'<rect x="0" y="0" width="{2 * PANEL_W}" height="{PANEL_H + 20}" fill="white"/>',
    '<text x="12" y="18" font-size="13" font-weight="bold">a) anchors as listed, their spanning tree</text>',
    f'<text x="{PANEL_W + 12}" y="18" font-size="13" font-weight="bold">b) the rows, numbered across the '
    "field</text>",
]
# Panel a: tree links, the bridge dashed, anchors with their file order.
for a, b, d in edges:
    (x1, y1), (x2, y2) = px(anchors[a], 0), px(anchors[b], 0)
    if (a, b) == bridge[:2]:
        out.append(f'<line x1="{x1:.1f}" y1="{y1:.1f}" x2="{x2:.1f}" y2="{y2:.1f}" stroke="{RED}" '
                   'stroke-width="1.5" stroke-dasharray="5 3"/>')
        mx, my = (x1 + x2) / 2, (y1 + y2) / 2
        out.append(f'<text x="{mx + 6:.1f}" y="{my:.1f}" fill="{RED}">longest link, {d:.1f} m:</text>')
        out.append(f'<text x="{mx + 6:.1f}" y="{my + 13:.1f}" fill="{RED}">cut between the edges</text>')
    else:
        out.append(f'<line x1="{x1:.1f}" y1="{y1:.1f}" x2="{x2:.1f}" y2="{y2:.1f}" stroke="{ORANGE}" '
                   'stroke-width="2"/>')
for i, p in enumerate(anchors):
    x, y = px(p, 0)
    out.append(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="3.5" fill="{BLACK}"/>')
    dy = 14 if p[1] < 1 else -7
    out.append(f'<text x="{x - 8:.1f}" y="{y + dy:.1f}">{names[i]}</text>')
x, y = px(anchors[0], 0)
out.append(f'<text x="{x - 40:.1f}" y="{y + 28:.1f}" fill="{GREY}">first anchor of the file</text>')
out.append(f'<text x="12" y="{PANEL_H + 2}" fill="{ORANGE}">the headland edges: chains of links about one row '
           "spacing long</text>")
# Panel b: rows with direction and number.
for k, (s, e) in enumerate(rows):
    (x1, y1), (x2, y2) = px(anchors[s], 1), px(anchors[e], 1)
    out.append(f'<line x1="{x1:.1f}" y1="{y1:.1f}" x2="{x2:.1f}" y2="{y2:.1f}" stroke="{BLUE}" '
               'stroke-width="2" marker-end="url(#arrow)"/>')
    out.append(f'<text x="{(x1 + x2) / 2 + 4:.1f}" y="{(y1 + y2) / 2:.1f}" fill="{BLUE}">{k + 1}</text>')
for i, p in enumerate(anchors):
    x, y = px(p, 1)
    out.append(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="3.5" fill="{BLACK}"/>')
    dy = 14 if p[1] < 1 else -7
    out.append(f'<text x="{x - 8:.1f}" y="{y + dy:.1f}">{names[i]}</text>')
lines = [f"row {k + 1}: {names[s]} -> {names[e]}" for k, (s, e) in enumerate(rows)]
for k, line in enumerate(lines):
    out.append(f'<text x="{2 * PANEL_W - 120}" y="{60 + 14 * k}" font-family="monospace">{line}</text>')
out.append(f'<text x="{PANEL_W + 12}" y="{PANEL_H + 2}" fill="{BLUE}">row 1: the outer row nearest the first '
           "anchor; every start on row 1's headland</text>")
out.append("</svg>")

target = pathlib.Path(__file__).resolve().parent / "images" / "row-pairing.svg"
target.write_text("\n".join(out) + "\n")
print(f"{target}: " + "; ".join(lines))
