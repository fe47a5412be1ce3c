# Paper 003, fig. 8 (our design): walls W1-W5, six objects of different
# shapes (ids 1-6), a short narrow corridor (between W4 and the left arm of
# the U), a door frame in W1/W2 and a U-shaped obstacle opening toward the
# start, just above the goal. See zigzag.world.yaml for the format; `id`
# marks the numbered objects (u_shape_unknown leaves 2, 4, 5, 6 unmapped).
#
# The door (1.4 m wide) sits close to the straight start-goal line and the
# corridors beside the U are about 1.1 m (left) and 1.0 m (right) wide.
#
# The objects left unmapped in u_shape_unknown (2, 4, 5, 6) stand on the
# route the planners take on that known map, so that each scenario makes
# the robot replan and drive a different path (docs/models/p003.md gives
# the measured effect):
#   2  a box beside the start, on the way to the door: every known-map
#      route crosses it after inflation, so scenarios B-E all replan there;
#   4  a small diamond on the left corridor's west side: narrows it to
#      ~0.7 m (C bends round it);
#   5  a disc on the leg from the left corridor to the goal (D detours);
#   6  a pentagon below that leg, closing the detour under 5 (E).
# With every object mapped (u_shape, table 3) the cheapest route takes the
# right corridor; its string-pulled A* path has four turning points.
name: u_shape
resolution: 0.05
origin: [-1.5, -4.5]
size: [6.0, 6.5]          # 120 x 130 cells
fill: free
inflate: 0.2
start: [0.0, 0.0]
goal: [1.67, -3.24]
shapes:
  - {name: border_south, rect: [-1.5, -4.5, 4.5, -4.4]}
  - {name: border_north, rect: [-1.5, 1.9, 4.5, 2.0]}
  - {name: border_west, rect: [-1.5, -4.5, -1.4, 2.0]}
  - {name: border_east, rect: [4.4, -4.5, 4.5, 2.0]}
  - {name: W1, rect: [-1.5, -0.8, 0.55, -0.65]}
  - {name: door_post_left, rect: [0.55, -0.95, 0.7, -0.5]}
  - {name: door_post_right, rect: [2.1, -0.95, 2.25, -0.5]}   # door opening x in [0.7, 2.1]
  - {name: W2, rect: [2.25, -0.8, 4.5, -0.65]}
  - {name: W3, rect: [2.2, 0.3, 2.35, 2.0]}
  - {name: W4, rect: [-0.05, -2.9, 0.1, -1.6]}
  - {name: W5, rect: [3.6, -3.6, 3.75, -1.6]}
  - name: U
    polygon: [[1.2, -1.6], [1.35, -1.6], [1.35, -2.4], [2.45, -2.4], [2.45, -1.6],
              [2.6, -1.6], [2.6, -2.55], [1.2, -2.55]]
  - {name: object_1, id: 1, circle: [-0.8, 0.8, 0.25]}
  - {name: object_2, id: 2, rect: [0.45, -0.15, 0.75, 0.15]}
  - {name: object_3, id: 3, polygon: [[2.6, 0.2], [3.4, 0.2], [3.0, 0.9]]}
  - {name: object_4, id: 4, polygon: [[0.38, -1.98], [0.5, -2.1], [0.38, -2.22], [0.26, -2.1]]}
  - {name: object_5, id: 5, circle: [1.1, -3.0, 0.1]}
  - name: object_6
    id: 6
    polygon: [[1.35, -3.5], [1.52, -3.62], [1.46, -3.82], [1.24, -3.82], [1.18, -3.62]]
