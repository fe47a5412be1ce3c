# Paper 003, fig. 7 (our design): a wide corridor from the start leads into a
# narrow, twisting corridor that ends at the goal. At the bottom of the wide
# corridor a dead-end pocket (centre near (0.65, -3.05)) traps methods that
# only follow the straight line.
#
# The narrow corridor zig-zags with bends of 60-95 degrees (legs at 30
# degrees to the horizontal, then a steep last leg up to the goal), so a
# polyline with one via point per bend fits inside it: k = 6 via points
# are enough, although the free band left by the 0.2 m inflation is only
# about 0.3 m wide.
#
# Rendered to zigzag.yaml + zigzag.pgm by tools/make_maps.py. Shapes are
# painted in order onto a map filled with `fill`; a cell takes a shape's
# `value` when its centre lies inside the shape (boundary included).
# Shape kinds: rect [xmin, ymin, xmax, ymax]; polygon [[x, y], ...];
# circle [x, y, r]; path [[x, y], ...] with `width` (one number, or one per
# segment): each segment a rectangle of that width, extended by half the
# width past both ends so consecutive segments join.
name: zigzag
resolution: 0.05
origin: [-6.5, -4.6]
size: [8.0, 6.0]          # metres (x, y): 160 x 120 cells
fill: occupied
inflate: 0.2              # robot radius used for collision (docs/models/p003.md)
start: [0.0, 0.0]
goal: [-5.76, -1.04]
pocket: [0.65, -3.05]     # centre of the trap pocket
shapes:
  - name: wide_corridor
    value: free
    rect: [-1.1, -2.6, 1.0, 1.0]
  - name: pocket
    value: free
    rect: [0.3, -3.5, 1.0, -2.6]
  - name: narrow_corridor
    value: free
    path: [[-0.9, -2.2], [-2.2, -2.95], [-3.5, -2.2], [-4.8, -2.95], [-5.76, -1.04]]
    width: [0.75, 0.7, 0.7, 0.65]   # mean 0.7 m
