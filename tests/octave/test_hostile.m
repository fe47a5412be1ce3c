% Hostile input for every ml_* wrapper: NaN, Inf, empty, wrong shapes and
% types, missing struct fields, too few arguments, unknown or malformed
% options, non-positive lengths and steps, crossed bounds, start or goal in
% an obstacle, unknown names, malformed map files, fuzzy text and LCPs.
% Each must raise motionlab:invalidArgument (or the documented other id)
% with a message that starts with the argument's name; a good call of each
% wrapper must still work. The table below must name every wrapper in
% bindings/octave/inst: a new wrapper without hostile cases fails the test.
inv = 'motionlab:invalidArgument';
inst = fileparts(which('ml_arm_fk'));
root = fileparts(fileparts(fileparts(inst)));

% ---- good values shared by the cases -------------------------------------
arm2 = ml_planar_arm([1 1]);
arm3 = ml_planar_arm([0.7 0.7 0.7]);
armb3 = ml_planar_arm([0.7 0.7 0.7], [3.6 0], pi);
occ = false(5); occ(3, 3) = true;
m5 = ml_grid_map(occ, 1);
fld = ml_potential_field([100 100], [30 10; 30 50; 50 10]);
lf = ml_line_obstacle_field([1.2 -1.0 1.2 -0.4], [1.7 0.5]);
fs = ml_fuzzy_correction_unit();
spl = ml_cubic_spline([0 1 2], [0 0.5 1.2]');
spl = orderfields(spl, [find(strcmp(fieldnames(spl), 'breaks')); find(~strcmp(fieldnames(spl), 'breaks'))]);  % a field that is read first
floor_poly = [-9 -1; 9 -1; 9 0; -9 0];
probot = ml_point_robot({floor_poly}, [2 1 0.5]);
dyn = ml_two_link_dynamics([3 3 0.3]);
cost8 = ml_via_point_cost(ml_grid_map(false(8), 1), [1 1], [7 7], 'k', 2);
lidar = ml_lidar();
base = ml_mecanum();
cell2 = ml_two_arm_cell(arm3, armb3);
c3 = ml_p000_case('3dof', 'static', 'I');
nav = ml_grid_map(false(20, 40), 0.05);
fin = struct('name', 'service', 'range', [0 10], ...
             'terms', {{'poor', 'left_shoulder', [0 5]; 'good', 'right_shoulder', [5 10]}});
fout = struct('name', 'tip', 'range', [0 30], ...
              'terms', {{'low', 'triangle', [0 5 10]; 'high', 'triangle', [20 25 30]}});
frules = sprintf('if service is poor then tip is low\nif service is good then tip is high');

% Files: a good map, and broken ones (bad YAML, missing image, truncated
% PGM, wrong magic, bad header).
d = tempname(); mkdir(d);
ml_map_save(ml_grid_map(occ, 0.5), fullfile(d, 'good.yaml'));
good_yaml = fullfile(d, 'good.yaml');
wf = @(name, text) hostile_write(fullfile(d, name), text);
wf('bad.yaml', sprintf('image: good.pgm\nresolution: [0.5\norigin: {\n'));
wf('nores.yaml', sprintf('image: good.pgm\norigin: [0, 0, 0]\n'));
wf('negres.yaml', sprintf('image: good.pgm\nresolution: -0.5\norigin: [0, 0, 0]\n'));
wf('noimage.yaml', sprintf('image: missing.pgm\nresolution: 0.5\norigin: [0, 0, 0]\n'));
wf('trunc.pgm', [sprintf('P5\n5 5\n255\n') char(255 * ones(1, 7))]);
wf('trunc.yaml', sprintf('image: trunc.pgm\nresolution: 0.5\norigin: [0, 0, 0]\n'));
wf('magic.pgm', [sprintf('P2\n5 5\n255\n') char(255 * ones(1, 25))]);
wf('magic.yaml', sprintf('image: magic.pgm\nresolution: 0.5\norigin: [0, 0, 0]\n'));
wf('header.pgm', [sprintf('P5\n-5 x\n255\n') char(255 * ones(1, 25))]);
wf('header.yaml', sprintf('image: header.pgm\nresolution: 0.5\norigin: [0, 0, 0]\n'));
wf('maxval.pgm', [sprintf('P5\n5 5\n0\n') char(zeros(1, 25))]);
wf('maxval.yaml', sprintf('image: maxval.pgm\nresolution: 0.5\norigin: [0, 0, 0]\n'));
wf('empty.yaml', '');
wf('thresh.yaml', sprintf('image: good.pgm\nresolution: 0.5\norigin: [0, 0, 0]\noccupied_thresh: 2\n'));
copyfile(fullfile(d, 'good.pgm'), fullfile(d, 'g2.pgm'));

% ---- the table: wrapper, good positional args, spec per arg, options, #required
% spec kinds are documented in hostile_mutations.m.
T = {
 'ml_arm_end_effector', {arm2, [0 0]}, {'struct:arm', 'num:q'}, {}, 2
 'ml_arm_fk', {arm2, [0 0]}, {'struct:arm', 'num:q'}, {}, 2
 'ml_arm_fk_batch', {arm2, [0 0; pi 0; 1 1]}, {'struct:arm', 'mat:Q'}, {}, 2
 'ml_arm_jacobian', {arm2, [0 0]}, {'struct:arm', 'num:q'}, {}, 2
 'ml_arm_segments', {arm2, [0 0]}, {'struct:arm', 'num:q'}, {}, 2
 'ml_astar', {m5, [0.5 0.5], [4.5 2.5]}, {'struct:m', 'num:start', 'num:goal'}, {'inflate', 'num'}, 3
 'ml_coa', {'sphere', -5 * ones(1, 2), 5 * ones(1, 2), 'max_iterations', 3}, {'cost:cost', 'num:lower', 'num:upper', '', ''}, ...
   {'population', 'posint'; 'max_eggs', 'posint'; 'alpha', 'num'; 'seed', 'posint'; 'variance_tol', 'num'; 'motion_coefficient', 'num'; 'target_cost', 'nf'}, 3
 'ml_complementarity_step', {probot, [0 0.015], [0 -1]}, {'struct:robot', 'num:q', 'num:v'}, ...
   {'h', 'pos'; 'eps', 'pos'; 'u', 'num'; 'lcp', 'str'}, 3
 'ml_contour_lines', {linspace(-2, 2, 21), linspace(-2, 2, 21), ones(21), 0.5}, {'num:xs', 'num:ys', '', 'num:level'}, {}, 4
 'ml_cost_evaluate', {cost8, [2 3 4 5]}, {'struct:c', 'nf:X'}, {}, 2
 'ml_cost_path', {cost8, [2 3 4 5]}, {'struct:c', 'num:x'}, {}, 2
 'ml_cspace_axis', {8}, {'pos:resolution'}, {}, 0
 'ml_cspace_map', {arm2, [1.2 -1.0 1.2 -0.4], [], 'resolution', 16}, {'struct:arm', 'num0:segments', 'num0:circles', '', ''}, ...
   {'clearance', 'num'; 'resolution', 'posint'}, 3
 'ml_cspace_potential', {arm2, lf, 'resolution', 16}, {'struct:arm', 'struct:field', '', ''}, ...
   {'resolution', 'posint'; 'samples_per_link', 'posint'}, 2
 'ml_cubic_spline', {[0 1 2], [0 0.5 1.2]'}, {'num:t', 'num:Q'}, {}, 2
 'ml_emcoa', {'sphere', -5 * ones(1, 2), 5 * ones(1, 2), 'max_iterations', 3}, {'cost:cost', 'num:lower', 'num:upper', '', ''}, ...
   {'b', 'num'; 'mc_cap', 'num'; 'sigma', 'num'; 'clusters', 'posint'}, 3
 'ml_emcoa_motion_coefficient', {0.5, 1, true}, {'', '', 'bool:inside'}, {}, 3
 'ml_field_force', {fld, [3 4; 5 6; 7 8]}, {'struct:f', 'mat:P'}, {'part', 'str'}, 2
 'ml_field_grid', {fld, 0:10:100, 0:20:100}, {'struct:f', 'num:xs', 'num:ys'}, {}, 3
 'ml_field_potential', {fld, [3 4; 5 6; 7 8]}, {'struct:f', 'mat:P'}, {'part', 'str'}, 2
 'ml_fitness_space', {arm2, lf, [1.7 0.5], 'resolution', 16}, {'struct:arm', 'struct:field', 'num:goal', '', ''}, ...
   {'resolution', 'posint'; 'samples_per_link', 'posint'}, 3
 'ml_follow_path', {[0 0; 3 0; 3 1]}, {'mat:path'}, {'v_max', 'pos'; 'a_max', 'pos'; 'dt', 'pos'; 'v0', 'num'}, 1
 'ml_fugatp_correction', {arm3, [0.3 -0.1 -0.1], [1.9 -0.5], 2.0, armb3, [0 0 0]}, ...
   {'struct:arm', 'num:q', 'num:goal', 'num:start_error', 'struct:other', 'num:q_other'}, {'s', 'pos'; 'r', 'pos'}, 6
 'ml_fugatp_fitness', {arm3, [0 0 0], [2.1 0]}, {'struct:arm', 'num:q', 'num:goal'}, {}, 3
 'ml_fugatp_link_apf', {arm3, [pi/2 0 0], armb3, [0 0 0]}, {'struct:arm', 'num:q', 'struct:other', 'num:q_other'}, {'s', 'pos'; 'beta', 'num'}, 4
 'ml_fuzzy_correction_unit', {}, {}, {}, 0
 'ml_fuzzy_evaluate', {fs, [1 0.8 0.5; 0 0.5 0.5]}, {'struct:fs', 'nf:X'}, {'defuzzifier', 'str'}, 2
 'ml_fuzzy_from_fll', {fs.fll}, {'str:fll'}, {}, 1
 'ml_fuzzy_membership', {fs, 'apf', 'med', [0.2 0.5]}, {'struct:fs', 'str:variable', 'str:term', 'num0:x'}, {}, 4
 'ml_fuzzy_system', {fin, fout, frules}, {'struct0:inputs', 'struct0:outputs', 'str:rules'}, {'name', 'text'}, 3
 'ml_fuzzy_to_fll', {fs}, {'struct:fs'}, {}, 1
 'ml_ga', {'sphere', -5 * ones(1, 2), 5 * ones(1, 2), 'generations', 3}, {'cost:cost', 'num:lower', 'num:upper', '', ''}, ...
   {'population', 'posint'; 'generations', 'posint'; 'selection', 'str'; 'crossover', 'str'; 'crossover_prob', 'num'; ...
    'mutation_prob', 'num'; 'mutation_sigma', 'num'; 'elites', 'posint'; 'seed', 'posint'; 'tournament_size', 'posint'}, 3
 'ml_grid_map', {occ, 0.5}, {'', 'pos:resolution'}, {}, 2
 'ml_grid_map_load', {good_yaml}, {'str:path'}, {}, 1
 'ml_ik_halfangle', {1, 1, [1 1; 3 0; 0.5 0.5]}, {'pos:L1', 'pos:L2', 'mat:targets'}, {'base', 'num'; 'base_angle', 'num'}, 3
 'ml_ik_jacobian', {arm2, [1 1], [0.5 0.5]}, {'struct:arm', 'num:target', 'num:q0'}, ...
   {'tol', 'pos'; 'max_iterations', 'posint'; 'damping', 'num0'; 'reshape_singular_start', 'bool'; 'lower', 'nf'; 'upper', 'nf'}, 3
 'ml_kino_rrt', {dyn, [0.2 0.3 0 0], [0.5 0.3 0 0], 'max_nodes', 20, 'max_iterations', 20, 'seed', 1}, ...
   {'struct:robot', 'num:start', 'num:goal', '', '', '', '', '', ''}, ...
   {'propagation', 'str'; 'dt', 'pos'; 'h', 'pos'; 'max_nodes', 'posint'; 'seed', 'posint'; 'goal_tol', 'pos'; 'goal_bias', 'num'; 'Kp', 'num'; 'lower', 'num'}, 3
 'ml_lcp_enum', {[2 1; 1 2], [-5; -6]}, {'nf:M', 'nf:q'}, {}, 2
 'ml_lcp_lemke', {[2 1; 1 2], [-5; -6]}, {'nf:M', 'nf:q'}, {'max_pivots', 'posint'}, 2
 'ml_lcp_pgs', {[2 1; 1 2], [-5; -6]}, {'nf:M', 'nf:q'}, {'omega', 'pos'; 'tol', 'pos'; 'max_iterations', 'posint'}, 2
 'ml_level_expansion', {dyn, [0.2 0.3 0 0], [0.5 0.3 0 0], 'max_levels', 1, 'max_nodes', 20}, ...
   {'struct:robot', 'num:start', 'num:goal', '', '', '', ''}, {'dt', 'pos'; 'max_levels', 'posint'; 'propagation', 'str'}, 3
 'ml_lfield_grid', {lf, 0:0.5:2, -1:0.5:1}, {'struct:f', 'num:xs', 'num:ys'}, {'part', 'str'}, 3
 'ml_lfield_potential', {lf, [1 2; 0 0; 1 1]}, {'struct:f', 'mat:P'}, {'part', 'str'}, 2
 'ml_lidar', {}, {}, {'range_min', 'num'; 'range_max', 'pos'; 'fov', 'pos'; 'step', 'pos'; 'rate', 'pos'; 'noise_sigma', 'num'; 'seed', 'posint'}, 0
 'ml_lidar_scan', {lidar, nav, [0.5 0.5 0]}, {'struct:lidar', 'struct:m', 'num:pose'}, {}, 3
 'ml_line_obstacle_field', {[1.2 -1.0 1.2 -0.4], [1.7 0.5]}, {'num0:segments', 'num:goal'}, {'s', 'pos'; 'r', 'pos'; 'beta', 'num'; 'm', 'num'}, 2
 'ml_map_clearance', {m5}, {'struct:m'}, {}, 1
 'ml_map_inflate', {m5, 0.5}, {'struct:m', 'num:radius'}, {}, 2
 'ml_map_is_occupied', {m5, [0.5 0.5; 1 1; 2 2]}, {'struct:m', 'mat:P'}, {}, 2
 'ml_map_polyline_collides', {m5, [0.5 0.5; 4.5 0.5; 4.5 4.5]}, {'struct:m', 'mat:P'}, {}, 2
 'ml_map_save', {m5, fullfile(d, 'saved.yaml')}, {'struct:m', 'str:path'}, {}, 2
 'ml_map_to_cell', {m5, [0.5 0.5; 1 1; 2 2]}, {'struct:m', 'mat:P'}, {}, 2
 'ml_map_to_world', {m5, [1 1; 2 3; 4 4]}, {'struct:m', 'mat:C'}, {}, 2
 'ml_mcoa', {'sphere', -5 * ones(1, 2), 5 * ones(1, 2), 'max_iterations', 3}, {'cost:cost', 'num:lower', 'num:upper', '', ''}, ...
   {'sigma', 'num'; 'motion_coefficient', 'num'; 'min_eggs', 'posint'; 'max_population', 'int'; 'kmeans_iterations', 'posint'}, 3
 'ml_mecanum', {0.05, 0.2, 0.15}, {'pos:r', 'pos:half_wheelbase', 'pos:half_track'}, {}, 0
 'ml_mecanum_forward', {base, [2 2 2 2]}, {'struct:base', 'num:wheels'}, {}, 2
 'ml_mecanum_inverse', {base, [0.3 0 0]}, {'struct:base', 'num:twist'}, {}, 2
 'ml_min_node_spacing', {0, 0, 0.5, 1.2, 0, 1.0}, {'num:p0', 'num:v0', 'num:p1', 'num:p2', 'num:v2', 'pos:v_max'}, {}, 6
 'ml_navigate', {nav, nav, [0.3 0.5], [1.7 0.5]}, {'struct:world', 'struct:known', 'num:start', 'num:goal'}, ...
   {'planner', 'str'; 'seed', 'posint'; 'robot_radius', 'num'; 'v_max', 'pos'; 'a_max', 'pos'; 'dt', 'pos'; 'max_time', 'pos'; 'max_replans', 'posint'}, 4
 'ml_p000_case', {'3dof', 'static', 'I'}, {'str:dof', 'str:mode', 'str:name'}, {}, 3
 'ml_p004_example', {1}, {'num:n'}, {}, 1
 'ml_plan_arm_trajectory', {ml_planar_arm([60 60], [100 0], 0), fld, [0 0], 'n_nodes', 4}, {'struct:arm', 'struct:f', 'num:start', '', ''}, ...
   {'n_nodes', 'posint'; 'elbow', 'str'; 'v_max', 'pos'; 'step', 'pos'; 'max_iterations', 'posint'}, 3
 'ml_plan_fugatp', {c3.cell, c3, 'max_segments', 2}, {'struct:cell', '', '', ''}, ...
   {'max_segments', 'posint'; 'population', 'posint'; 'generations', 'posint'; 'dq_max', 'num'; 'fuzzy', 'bool'; 'seed', 'posint'; 'goal_tol', 'pos'; 'variant', 'str'}, 2
 'ml_plan_gradient', {fld, [0 0], 'max_iterations', 50}, {'struct:f', 'num:start', '', ''}, ...
   {'step', 'pos'; 'goal_tol', 'pos'; 'max_iterations', 'posint'; 'escape', 'bool'; 'seed', 'posint'; 'n_walk', 'posint'; 'max_escapes', 'posint'; 'oscillation_lag', 'posint'; 'progress_window', 'posint'}, 2
 'ml_planar_arm', {[1 1], [0 0], 0}, {'pos:lengths', 'num:base', 'num:base_angle'}, {}, 1
 'ml_plot_arm', {arm2, [0 0; 1 1; 0.5 0.5], 'size', [64 48]}, {'', 'mat:Q', '', ''}, ...
   {'target', 'num0'; 'segments', 'num0'; 'title', 'text'; 'size', 'num'; 'xlim', 'num0'; 'legend', 'str'; 'dpi', 'pos'; 'grid', 'bool'}, 2
 'ml_plot_field', {fld, 'size', [64 48], 'n', 11}, {'struct:f', '', '', '', ''}, ...
   {'start', 'num0'; 'n', 'posint'; 'cap', 'num'; 'colormap', 'str'; 'colorbar', 'bool'; 'title', 'text'; 'size', 'num'; 'xlim', 'num0'; 'legend', 'str'; 'dpi', 'pos'; 'grid', 'bool'}, 1
 'ml_plot_map', {m5, 'size', [64 48]}, {'struct:m', '', ''}, ...
   {'start', 'num0'; 'goal', 'num0'; 'inflate', 'num'; 'title', 'text'; 'size', 'num'; 'xlim', 'num0'; 'legend', 'str'; 'dpi', 'pos'; 'grid', 'bool'}, 1
 'ml_plot_path', {[0 0; 1 1; 2 0], 'size', [64 48]}, {'', '', ''}, ...
   {'start', 'num0'; 'goal', 'num0'; 'inflate', 'num'; 'title', 'text'; 'size', 'num'; 'xlim', 'num0'; 'legend', 'str'; 'dpi', 'pos'; 'grid', 'bool'}, 1
 'ml_plot_quiver', {fld, 'size', [64 48], 'n', 5}, {'struct:f', '', '', '', ''}, ...
   {'start', 'num0'; 'n', 'posint'; 'normalize', 'bool'; 'color', 'str'; 'title', 'text'; 'size', 'num'; 'xlim', 'num0'; 'legend', 'str'; 'dpi', 'pos'; 'grid', 'bool'}, 1
 'ml_point_polygon_distance', {[2 0.5], [0 0; 1 0; 1 1; 0 1]}, {'num:p', 'mat:vertices'}, {}, 2
 'ml_point_robot', {{floor_poly}, [2 1 0.5]}, {'', 'num0:circles'}, {'mass', 'pos'}, 2
 'ml_point_segment_distance', {[1 1], [0 0], [2 0]}, {'num:p', 'num:a', 'num:b'}, {}, 3
 'ml_potential_field', {[100 100], [30 10; 30 50; 50 10]}, {'num:goal', 'num0:obstacles'}, {'zeta', 'pos'; 'd', 'pos'; 'eta', 'pos'; 'rho0', 'pos'}, 2
 'ml_propagate', {probot, [0 0.5], [0 0], 'duration', 0.05}, {'struct:robot', 'num:q0', 'num:v0', '', ''}, ...
   {'duration', 'pos'; 'method', 'str'; 'h', 'pos'; 'q_goal', 'num'; 'Kp', 'num'}, 3
 'ml_segment_intersection', {[0 0], [2 2], [0 2], [2 0]}, {'num:p0', 'num:p1', 'num:q0', 'num:q1'}, {}, 4
 'ml_segment_segment_distance', {[0 1], [2 1], [1 -1], [1 0]}, {'num:p0', 'num:p1', 'num:q0', 'num:q1'}, {}, 4
 'ml_segments_intersect', {[0 0], [2 2], [0 2], [2 0]}, {'num:p0', 'num:p1', 'num:q0', 'num:q1'}, {}, 4
 'ml_spline_eval', {spl, [0 0.5 1.5], 1}, {'struct:s', 'num0:t', 'num:derivative'}, {}, 2
 'ml_time_optimal_spline', {[0 0; 1 0.5; 1.5 2], 1, 2, 10}, {'num:Q', 'pos:v_max', 'pos:a_max', 'pos:j_max'}, ...
   {'v_start', 'num0'; 'v_end', 'num0'; 'xtol_rel', 'pos'; 'max_evaluations', 'posint'}, 4
 'ml_two_arm_cell', {arm3, armb3}, {'struct:arm_a', 'struct:arm_b'}, {}, 2
 'ml_two_cubic', {0, 0, 0.5, 1.2, 0, 1, 0}, {'num:p0', 'num:v0', 'num:p1', 'num:p2', 'num:v2', 'pos:ts', 'num:t0'}, {}, 6
 'ml_two_link_dynamics', {[1.2 0.9 0.3]}, {'num0:circles'}, {'m1', 'pos'; 'l1', 'pos'; 'r1', 'pos'; 'I1', 'pos'}, 1
 'ml_via_point_cost', {ml_grid_map(false(8), 1), [1 1], [7 7]}, {'struct:m', 'num:start', 'num:goal'}, ...
   {'k', 'posint'; 'r_o', 'num'; 'gamma', 'num'; 'c_coll', 'num'; 'inflate', 'num'}, 3
 'MlObject', {}, {}, {}, 0
 'MlGridMap', {occ, 0.5}, {'', 'pos:resolution'}, {}, 2
 'MlPotentialField', {[100 100], [30 10; 30 50; 50 10]}, {'num:goal', 'num0:obstacles'}, {'zeta', 'pos'; 'd', 'pos'; 'eta', 'pos'; 'rho0', 'pos'}, 2
 'MlLineObstacleField', {[1.2 -1.0 1.2 -0.4], [1.7 0.5]}, {'num0:segments', 'num:goal'}, {'s', 'pos'; 'r', 'pos'; 'beta', 'num'; 'm', 'num'}, 2
 'MlFuzzySystem', {fin, fout, frules}, {'struct0:inputs', 'struct0:outputs', 'str:rules'}, {'name', 'text'}, 3
 'MlOptimizer', {'emcoa', -5 * ones(1, 2), 5 * ones(1, 2), 'max_iterations', 3}, {'str:kind', 'num:lower', 'num:upper', '', ''}, ...
   {'b', 'num'; 'mc_cap', 'num'; 'sigma', 'num'; 'clusters', 'posint'; 'seed', 'posint'}, 3
 'MlCOA', {-5 * ones(1, 2), 5 * ones(1, 2), 'max_iterations', 3}, {'num:lower', 'num:upper', '', ''}, ...
   {'population', 'posint'; 'max_eggs', 'posint'; 'alpha', 'num'; 'seed', 'posint'; 'variance_tol', 'num'; 'motion_coefficient', 'num'; 'target_cost', 'nf'}, 2
 'MlMCOA', {-5 * ones(1, 2), 5 * ones(1, 2), 'max_iterations', 3}, {'num:lower', 'num:upper', '', ''}, ...
   {'sigma', 'num'; 'motion_coefficient', 'num'; 'min_eggs', 'posint'; 'max_population', 'int'; 'kmeans_iterations', 'posint'}, 2
 'MlEMCOA', {-5 * ones(1, 2), 5 * ones(1, 2), 'max_iterations', 3}, {'num:lower', 'num:upper', '', ''}, ...
   {'b', 'num'; 'mc_cap', 'num'; 'sigma', 'num'; 'clusters', 'posint'}, 2
 'MlGA', {-5 * ones(1, 2), 5 * ones(1, 2), 'generations', 3}, {'num:lower', 'num:upper', '', ''}, ...
   {'population', 'posint'; 'generations', 'posint'; 'selection', 'str'; 'crossover', 'str'; 'crossover_prob', 'num'; ...
    'mutation_prob', 'num'; 'mutation_sigma', 'num'; 'elites', 'posint'; 'seed', 'posint'; 'tournament_size', 'posint'}, 2
};

% ---- hand-written cases: {wrapper, label, thunk, ids, fragment} -----------
E = {
 'ml_arm_fk', 'q one too long', @() ml_arm_fk(arm2, [0 0 0]), inv, 'q'
 'ml_arm_fk', 'q one too short', @() ml_arm_fk(arm2, 0), inv, 'q'
 'ml_arm_fk', 'lengths field NaN', @() ml_arm_fk(setfield(arm2, 'lengths', [1 NaN]), [0 0]), inv, 'lengths'
 'ml_arm_fk', 'lengths field negative', @() ml_arm_fk(setfield(arm2, 'lengths', [1 -1]), [0 0]), inv, 'lengths'
 'ml_arm_fk', 'base field wrong size', @() ml_arm_fk(setfield(arm2, 'base', [0 0 0]), [0 0]), inv, 'base'
 'ml_arm_fk', 'q matrix', @() ml_arm_fk(arm2, [0 0; 0 0]), inv, 'q'
 'ml_arm_jacobian', 'q wrong size', @() ml_arm_jacobian(arm2, [0 0 0]), inv, 'q'
 'ml_arm_segments', 'q wrong size', @() ml_arm_segments(arm3, [0 0]), inv, 'q'
 'ml_arm_end_effector', 'q wrong size', @() ml_arm_end_effector(arm3, [0 0]), inv, 'q'
 'ml_arm_fk_batch', 'Q with n+1 columns', @() ml_arm_fk_batch(arm2, zeros(4, 3)), inv, 'Q'
 'ml_planar_arm', 'zero length', @() ml_planar_arm([1 0]), inv, 'lengths'
 'ml_planar_arm', 'no links', @() ml_planar_arm(zeros(1, 0)), inv, 'lengths'
 'ml_planar_arm', 'matrix lengths', @() ml_planar_arm([1 1; 1 1]), inv, 'lengths'
 'ml_planar_arm', 'base three values', @() ml_planar_arm([1 1], [0 0 0]), inv, 'base'
 'ml_planar_arm', 'base_angle vector', @() ml_planar_arm([1 1], [0 0], [0 0]), inv, 'base_angle'
 'ml_ik_jacobian', 'q0 wrong size', @() ml_ik_jacobian(arm2, [1 1], [0 0 0]), inv, 'q0'
 'ml_ik_jacobian', 'target three values', @() ml_ik_jacobian(arm2, [1 1 1], [0 0]), inv, 'target'
 'ml_ik_jacobian', 'lower above upper', @() ml_ik_jacobian(arm2, [1 1], [0.5 0.5], 'lower', [1 1], 'upper', [0 0]), inv, 'lower'
 'ml_ik_jacobian', 'lower NaN', @() ml_ik_jacobian(arm2, [1 1], [0.5 0.5], 'lower', [NaN 0]), inv, 'lower'
 'ml_ik_jacobian', 'lower wrong size', @() ml_ik_jacobian(arm2, [1 1], [0.5 0.5], 'lower', [0 0 0]), inv, 'lower'
 'ml_ik_jacobian', 'negative damping', @() ml_ik_jacobian(arm2, [1 1], [0.5 0.5], 'damping', -1), inv, 'damping'
 'ml_ik_jacobian', 'zero max_iterations', @() ml_ik_jacobian(arm2, [1 1], [0.5 0.5], 'max_iterations', 0), inv, 'max_iterations'
 'ml_ik_halfangle', 'targets three columns', @() ml_ik_halfangle(1, 1, [1 1 1]), inv, 'targets'
 'ml_ik_halfangle', 'base three values', @() ml_ik_halfangle(1, 1, [1 1], 'base', [0 0 0]), inv, 'base'
 'ml_cubic_spline', 't not increasing', @() ml_cubic_spline([0 2 1], [0 0.5 1.2]'), inv, 't'
 'ml_cubic_spline', 't repeated', @() ml_cubic_spline([0 1 1], [0 0.5 1.2]'), inv, 't'
 'ml_cubic_spline', 'Q rows do not match t', @() ml_cubic_spline([0 1 2], [0 0.5]'), inv, 'Q'
 'ml_cubic_spline', 'one node', @() ml_cubic_spline(0, 1), inv, 't'
 'ml_cubic_spline', 'v_start wrong size', @() ml_cubic_spline([0 1 2], [0 0; 1 1; 2 2], [0 0 0]), inv, 'v_start'
 'ml_cubic_spline', 'v_end NaN', @() ml_cubic_spline([0 1 2], [0 0.5 1.2]', 0, NaN), inv, 'v_end'
 'ml_spline_eval', 'derivative 4', @() ml_spline_eval(spl, 0.5, 4), inv, 'derivative'
 'ml_spline_eval', 'derivative -1', @() ml_spline_eval(spl, 0.5, -1), inv, 'derivative'
 'ml_spline_eval', 'derivative 1.5', @() ml_spline_eval(spl, 0.5, 1.5), inv, 'derivative'
 'ml_spline_eval', 'breaks decreasing', @() ml_spline_eval(setfield(spl, 'breaks', [2 1 0]), 0.5), inv, 's.breaks'
 'ml_spline_eval', 'coefs wrong size', @() ml_spline_eval(setfield(spl, 'coefs', zeros(3, 4)), 0.5), inv, 's.coefs'
 'ml_spline_eval', 'coefs NaN', @() ml_spline_eval(setfield(spl, 'coefs', NaN(2, 4)), 0.5), inv, 's.coefs'
 'ml_spline_eval', 'dim zero', @() ml_spline_eval(setfield(spl, 'dim', 0), 0.5), inv, 's.dim'
 'ml_two_cubic', 'zero ts', @() ml_two_cubic(0, 0, 0.5, 1.2, 0, 0), inv, 'ts'
 'ml_two_cubic', 'vector p0', @() ml_two_cubic([0 1], 0, 0.5, 1.2, 0, 1), inv, 'p0'
 'ml_min_node_spacing', 'zero v_max', @() ml_min_node_spacing(0, 0, 0.5, 1.2, 0, 0), inv, 'v_max'
 'ml_time_optimal_spline', 'one waypoint', @() ml_time_optimal_spline([0 0], 1, 2, 10), inv, 'Q'
 'ml_time_optimal_spline', 'v_max vector of wrong size', @() ml_time_optimal_spline([0 0; 1 0.5; 1.5 2], [1 1 1], 2, 10), inv, 'v_max'
 'ml_time_optimal_spline', 'v_start wrong size', @() ml_time_optimal_spline([0 0; 1 0.5; 1.5 2], 1, 2, 10, 'v_start', [0 0 0]), inv, 'v_start'
 'ml_potential_field', 'obstacles four columns', @() ml_potential_field([0 0], [1 2 3 4]), inv, 'obstacles'
 'ml_potential_field', 'goal three values', @() ml_potential_field([0 0 0], []), inv, 'goal'
 'ml_potential_field', 'zero rho0', @() ml_potential_field([0 0], [], 'rho0', 0), inv, 'rho0'
 'ml_field_potential', 'f.zeta negative', @() ml_field_potential(setfield(fld, 'zeta', -1), [0 0]), inv, 'zeta'
 'ml_field_potential', 'f.goal NaN', @() ml_field_potential(setfield(fld, 'goal', [NaN 0]), [0 0]), inv, 'f.goal'
 'ml_field_potential', 'P three columns', @() ml_field_potential(fld, [1 2 3]), inv, 'P'
 'ml_field_potential', 'part unknown', @() ml_field_potential(fld, [1 2], 'part', 'both'), inv, 'part'
 'ml_field_grid', 'xs matrix', @() ml_field_grid(fld, ones(2), 1:3), inv, 'xs'
 'ml_plan_gradient', 'start three values', @() ml_plan_gradient(fld, [0 0 0]), inv, 'start'
 'ml_plan_gradient', 'zero step', @() ml_plan_gradient(fld, [0 0], 'step', 0), inv, 'step'
 'ml_plan_gradient', 'start inside an obstacle', @() ml_plan_gradient(fld, [30 10]), inv, 'start'
 'ml_plan_arm_trajectory', 'elbow sideways', @() ml_plan_arm_trajectory(ml_planar_arm([60 60], [100 0], 0), fld, [0 0], 'elbow', 'sideways'), inv, 'elbow'
 'ml_plan_arm_trajectory', 'three-link arm', @() ml_plan_arm_trajectory(arm3, fld, [0 0]), inv, 'arm'
 'ml_plan_arm_trajectory', 'one node', @() ml_plan_arm_trajectory(ml_planar_arm([60 60], [100 0], 0), fld, [0 0], 'n_nodes', 1), inv, 'n_nodes'
 'ml_line_obstacle_field', 'segments three columns', @() ml_line_obstacle_field([1 2 3], [0 0]), inv, 'segments'
 'ml_lfield_potential', 'f.s negative', @() ml_lfield_potential(setfield(lf, 's', -1), [0 0]), inv, 's'
 'ml_lfield_potential', 'part unknown', @() ml_lfield_potential(lf, [0 0], 'part', 'both'), inv, 'part'
 'ml_lfield_grid', 'ys matrix', @() ml_lfield_grid(lf, 1:3, ones(2)), inv, 'ys'
 'ml_cspace_map', 'three-link arm too big a map', @() ml_cspace_map(arm3, [], [], 'resolution', 1e6), inv, 'resolution'
 'ml_cspace_map', 'four-link arm', @() ml_cspace_map(ml_planar_arm([1 1 1 1]), [], []), inv, 'arm'
 'ml_cspace_map', 'circles two columns', @() ml_cspace_map(arm2, [], [1 1]), inv, 'circles'
 'ml_cspace_map', 'negative circle radius', @() ml_cspace_map(arm2, [], [1 1 -0.5]), inv, 'circles'
 'ml_cspace_map', 'segments three columns', @() ml_cspace_map(arm2, [1 2 3], []), inv, 'segments'
 'ml_cspace_map', 'zero resolution', @() ml_cspace_map(arm2, [], [], 'resolution', 0), inv, 'resolution'
 'ml_cspace_axis', 'fraction', @() ml_cspace_axis(2.5), inv, 'resolution'
 'ml_cspace_potential', 'three-link arm', @() ml_cspace_potential(arm3, lf), inv, 'arm'
 'ml_fitness_space', 'goal three values', @() ml_fitness_space(arm2, lf, [1 1 1]), inv, 'goal'
 'ml_fitness_space', 'three-link arm', @() ml_fitness_space(arm3, lf, [1 1]), inv, 'arm'
 'ml_segments_intersect', 'p0 three values', @() ml_segments_intersect([0 0 0], [2 2], [0 2], [2 0]), inv, 'p0'
 'ml_point_polygon_distance', 'two vertices', @() ml_point_polygon_distance([0 0], [0 0; 1 0]), inv, 'vertices'
 'ml_point_polygon_distance', 'non-convex polygon', @() ml_point_polygon_distance([5 5], [0 0; 2 0; 1 0.2; 2 2; 0 2]), inv, 'vertices'
 'ml_point_polygon_distance', 'vertices three columns', @() ml_point_polygon_distance([0 0], [0 0 0; 1 0 0; 1 1 0]), inv, 'vertices'
 'ml_segment_intersection', 'q1 NaN', @() ml_segment_intersection([0 0], [2 2], [0 2], [NaN 0]), inv, 'q1'
 'ml_grid_map', 'occupied 3-D', @() ml_grid_map(false(2, 2, 2), 1), inv, 'occupied'
 'ml_grid_map', 'occupied char', @() ml_grid_map('ab', 1), inv, 'occupied'
 'ml_grid_map', 'occupied cell', @() ml_grid_map({true}, 1), inv, 'occupied'
 'ml_grid_map', 'occupied NaN', @() ml_grid_map([0 NaN], 1), inv, 'occupied'
 'ml_grid_map', 'origin three values', @() ml_grid_map(occ, 1, [0 0 0.5]), inv, 'origin'
 'ml_grid_map', 'origin Inf', @() ml_grid_map(occ, 1, [Inf 0]), inv, 'origin'
 'ml_grid_map_load', 'missing file', @() ml_grid_map_load(fullfile(d, 'none.yaml')), inv, '~none.yaml'
 'ml_grid_map_load', 'bad YAML', @() ml_grid_map_load(fullfile(d, 'bad.yaml')), inv, '~bad.yaml'
 'ml_grid_map_load', 'no resolution', @() ml_grid_map_load(fullfile(d, 'nores.yaml')), inv, '~nores.yaml'
 'ml_grid_map_load', 'negative resolution', @() ml_grid_map_load(fullfile(d, 'negres.yaml')), inv, '~negres.yaml'
 'ml_grid_map_load', 'image missing', @() ml_grid_map_load(fullfile(d, 'noimage.yaml')), inv, '~missing.pgm'
 'ml_grid_map_load', 'truncated PGM', @() ml_grid_map_load(fullfile(d, 'trunc.yaml')), inv, '~trunc.pgm'
 'ml_grid_map_load', 'wrong magic (P2)', @() ml_grid_map_load(fullfile(d, 'magic.yaml')), inv, '~magic.pgm'
 'ml_grid_map_load', 'bad PGM header', @() ml_grid_map_load(fullfile(d, 'header.yaml')), inv, '~header.pgm'
 'ml_grid_map_load', 'PGM maxval 0', @() ml_grid_map_load(fullfile(d, 'maxval.yaml')), inv, '~maxval.pgm'
 'ml_grid_map_load', 'empty YAML', @() ml_grid_map_load(fullfile(d, 'empty.yaml')), inv, '~empty.yaml'
 'ml_grid_map_load', 'occupied_thresh above 1', @() ml_grid_map_load(fullfile(d, 'thresh.yaml')), inv, '~thresh.yaml'
 'ml_grid_map_load', 'a PGM instead of YAML', @() ml_grid_map_load(fullfile(d, 'g2.pgm')), inv, '~g2.pgm'
 'ml_grid_map_load', 'a directory', @() ml_grid_map_load(d), inv, 'path'
 'ml_grid_map_load', 'empty path', @() ml_grid_map_load(''), inv, 'path'
 'ml_map_save', 'directory missing', @() ml_map_save(m5, fullfile(d, 'no', 'dir', 'x.yaml')), inv, 'path'
 'ml_map_save', 'empty path', @() ml_map_save(m5, ''), inv, 'path'
 'ml_map_inflate', 'negative radius', @() ml_map_inflate(m5, -1), inv, 'radius'
 'ml_map_to_world', 'fractional cell', @() ml_map_to_world(m5, [1.5 1]), inv, 'C'
 'ml_map_clearance', 'm.occupied wrong size', @() ml_map_clearance(setfield(m5, 'occupied', false(2))), inv, 'm'
 'ml_map_clearance', 'm.resolution zero', @() ml_map_clearance(setfield(m5, 'resolution', 0)), inv, 'resolution'
 'ml_map_clearance', 'm without occupied', @() ml_map_clearance(rmfield(m5, 'occupied')), inv, 'm'
 'ml_map_clearance', 'm without resolution', @() ml_map_clearance(rmfield(m5, 'resolution')), inv, 'm'
 'ml_map_clearance', 'm without origin', @() ml_map_clearance(rmfield(m5, 'origin')), inv, 'm'
 'ml_map_clearance', 'm.occupied NaN', @() ml_map_clearance(setfield(m5, 'occupied', NaN(5))), inv, 'm'
 'ml_map_clearance', 'm.origin NaN', @() ml_map_clearance(setfield(m5, 'origin', [NaN 0])), inv, 'm.origin'
 'ml_map_clearance', 'm.unknown wrong size', @() ml_map_clearance(setfield(m5, 'unknown', false(2))), inv, 'm'
 'ml_astar', 'm.occupied 3-D', @() ml_astar(setfield(m5, 'occupied', false(5, 5, 2)), [0.5 0.5], [4.5 4.5]), inv, 'm'
 'ml_cost_evaluate', 'c without map', @() ml_cost_evaluate(rmfield(cost8, 'map'), [2 3 4 5]), inv, 'c'
 'ml_cost_evaluate', 'c.k changed', @() ml_cost_evaluate(setfield(cost8, 'k', 2.5), [2 3 4 5]), inv, 'k'
 'ml_lidar_scan', 'lidar without seed', @() ml_lidar_scan(rmfield(lidar, 'seed'), nav, [0.5 0.5 0]), inv, 'lidar'
 'ml_mecanum_forward', 'base without half_track', @() ml_mecanum_forward(rmfield(base, 'half_track'), [1 1 1 1]), inv, 'base'
 'ml_spline_eval', 's without coefs', @() ml_spline_eval(rmfield(spl, 'coefs'), 0.5), inv, 's'
 'ml_spline_eval', 'dim huge', @() ml_spline_eval(setfield(spl, 'dim', 1e12), 0.5), inv, 's.dim'
 'ml_fuzzy_evaluate', 'X NaN names the input variable', @() ml_fuzzy_evaluate(fs, [NaN 0.5 0.5]), inv, 'side'
 'ml_fuzzy_evaluate', 'X Inf names the input variable', @() ml_fuzzy_evaluate(fs, [0 0.5 Inf]), inv, 'error'
 'ml_plan_fugatp', 'cell without arm_b', @() ml_plan_fugatp(rmfield(c3.cell, 'arm_b'), c3), inv, 'cell'
 'ml_kino_rrt', 'robot without kind', @() ml_kino_rrt(rmfield(dyn, 'kind'), [0.2 0.3 0 0], [0.5 0.3 0 0]), inv, 'robot'
 'ml_astar', 'start inside an obstacle', @() ml_astar(m5, [2.5 2.5], [4.5 4.5]), inv, 'start'
 'ml_astar', 'goal inside an obstacle', @() ml_astar(m5, [0.5 0.5], [2.5 2.5]), inv, 'goal'
 'ml_astar', 'start outside the map', @() ml_astar(m5, [-3 0.5], [4.5 4.5]), inv, 'start'
 'ml_astar', 'negative inflate', @() ml_astar(m5, [0.5 0.5], [4.5 4.5], 'inflate', -1), inv, 'inflate'
 'ml_via_point_cost', 'k fraction', @() ml_via_point_cost(m5, [0.5 0.5], [4.5 4.5], 'k', 1.5), inv, 'k'
 'ml_via_point_cost', 'negative r_o', @() ml_via_point_cost(m5, [0.5 0.5], [4.5 4.5], 'r_o', -1), inv, 'r_o'
 'ml_cost_evaluate', 'X wrong width', @() ml_cost_evaluate(cost8, [1 2 3]), inv, 'X'
 'ml_cost_path', 'x odd length', @() ml_cost_path(cost8, [1 2 3]), inv, 'x'
 'ml_coa', 'lower above upper', @() ml_coa('sphere', [1 1], [0 0]), inv, 'lower'
 'ml_coa', 'lower and upper sizes differ', @() ml_coa('sphere', [0 0], [1 1 1]), inv, 'upper'
 'ml_coa', 'handle returns the wrong size', @() ml_coa(@(X) 1, [0 0], [1 1], 'max_iterations', 2), inv, 'cost'
 'ml_coa', 'handle returns NaN', @() ml_coa(@(X) NaN(1, size(X, 2)), [0 0], [1 1], 'max_iterations', 2), inv, 'cost'
 'ml_coa', 'handle returns char', @() ml_coa(@(X) repmat('a', 1, size(X, 2)), [0 0], [1 1], 'max_iterations', 2), inv, 'cost'
 'ml_coa', 'handle errors', @() ml_coa(@(X) error('mine:boom', 'boom'), [0 0], [1 1], 'max_iterations', 2), 'motionlab:runtimeError', 'cost'
 'ml_coa', 'zero population', @() ml_coa('sphere', [0 0], [1 1], 'population', 0), inv, 'population'
 'ml_coa', 'min_eggs above max_eggs', @() ml_coa('sphere', [0 0], [1 1], 'min_eggs', 9, 'max_eggs', 2), inv, 'max_eggs'
 'ml_coa', 'empty box', @() ml_coa('sphere', zeros(1, 0), zeros(1, 0)), inv, 'lower'
 'ml_mcoa', 'lower above upper', @() ml_mcoa('sphere', [1 1], [0 0]), inv, 'lower'
 'ml_emcoa', 'lower above upper', @() ml_emcoa('sphere', [1 1], [0 0]), inv, 'lower'
 'ml_emcoa', 'negative b', @() ml_emcoa('sphere', [0 0], [1 1], 'b', -1), inv, 'b'
 'ml_emcoa', 'motion_coefficient is not an emcoa option', @() ml_emcoa('sphere', [0 0], [1 1], 'motion_coefficient', 2), inv, 'motion_coefficient'
 'ml_emcoa_motion_coefficient', 'U NaN', @() ml_emcoa_motion_coefficient(NaN, 1, true), inv, 'U'
 'ml_emcoa_motion_coefficient', 'U vector', @() ml_emcoa_motion_coefficient([0.5 0.5], 1, true), inv, 'U'
 'ml_emcoa_motion_coefficient', 'b char', @() ml_emcoa_motion_coefficient(0.5, 'b', true), inv, 'b'
 'ml_emcoa_motion_coefficient', 'cap zero', @() ml_emcoa_motion_coefficient(0.5, 1, false, 0), inv, 'cap'
 'ml_ga', 'lower above upper', @() ml_ga('sphere', [1 1], [0 0]), inv, 'lower'
 'ml_ga', 'selection unknown', @() ml_ga('sphere', [0 0], [1 1], 'selection', 'lottery'), inv, 'selection'
 'ml_ga', 'crossover_prob above 1', @() ml_ga('sphere', [0 0], [1 1], 'crossover_prob', 2), inv, 'crossover_prob'
 'ml_ga', 'elites above population', @() ml_ga('sphere', [0 0], [1 1], 'population', 4, 'elites', 5), inv, 'elites'
 'ml_ga', 'cut_at_substring (binary coding only)', @() ml_ga('sphere', [0 0], [1 1], 'cut_at_substring', true), inv, 'cut_at_substring'
 'ml_fuzzy_evaluate', 'X wrong width', @() ml_fuzzy_evaluate(fs, [1 2]), inv, 'X'
 'ml_fuzzy_evaluate', 'fs.fll garbage', @() ml_fuzzy_evaluate(setfield(fs, 'fll', sprintf('Engine: x\nInputVariable: ???')), [1 2 3]), inv, 'fll'
 'ml_fuzzy_evaluate', 'defuzzifier unknown', @() ml_fuzzy_evaluate(fs, [1 0.5 0.5], 'defuzzifier', 'median'), inv, 'defuzzifier'
 'ml_fuzzy_evaluate', 'fs.fll number', @() ml_fuzzy_evaluate(setfield(fs, 'fll', 5), [1 2 3]), inv, 'fs.fll'
 'ml_fuzzy_membership', 'unknown variable', @() ml_fuzzy_membership(fs, 'speed', 'med', 0.5), inv, 'variable'
 'ml_fuzzy_membership', 'unknown term', @() ml_fuzzy_membership(fs, 'apf', 'huge', 0.5), inv, 'term'
 'ml_fuzzy_from_fll', 'garbage', @() ml_fuzzy_from_fll('hello world'), inv, 'fll'
 'ml_fuzzy_from_fll', 'term with a bad kind', @() ml_fuzzy_from_fll(sprintf('Engine: e\nInputVariable: x\n  range: 0 1\n  term: a Blob 0 1\n')), inv, 'fll'
 'ml_fuzzy_from_fll', 'range reversed', @() ml_fuzzy_from_fll(sprintf('Engine: e\nInputVariable: x\n  range: 1 0\n')), inv, 'fll'
 'ml_fuzzy_from_fll', 'range NaN', @() ml_fuzzy_from_fll(sprintf('Engine: e\nInputVariable: x\n  range: nan 1\n')), inv, 'fll'
 'ml_fuzzy_from_fll', 'triangle with two parameters', @() ml_fuzzy_from_fll(sprintf('Engine: e\nInputVariable: x\n  range: 0 1\n  term: a Triangle 0 1\n')), inv, 'fll'
 'ml_fuzzy_from_fll', 'rule with an unknown term', @() ml_fuzzy_from_fll(strrep(fs.fll, 'is med', 'is medium')), inv, 'fll'
 'ml_fuzzy_from_fll', 'truncated text', @() ml_fuzzy_from_fll(fs.fll(1:strfind(fs.fll, 'Triangle 0 0.2 0.4') + 5)), inv, 'fll'
 'ml_fuzzy_from_fll', 'a number', @() ml_fuzzy_from_fll(5), inv, 'fll'
 'ml_fuzzy_system', 'rule with an unknown variable', @() ml_fuzzy_system(fin, fout, 'if speed is poor then tip is low'), inv, 'rules'
 'ml_fuzzy_system', 'rule with an unknown term', @() ml_fuzzy_system(fin, fout, 'if service is great then tip is low'), inv, 'rules'
 'ml_fuzzy_system', 'rule without then', @() ml_fuzzy_system(fin, fout, 'if service is poor tip is low'), inv, 'rules'
 'ml_fuzzy_system', 'rule output is an input', @() ml_fuzzy_system(fin, fout, 'if service is poor then service is good'), inv, 'rules'
 'ml_fuzzy_system', 'empty rule text', @() ml_fuzzy_system(fin, fout, 'if'), inv, 'rules'
 'ml_fuzzy_system', 'range reversed', @() ml_fuzzy_system(setfield(fin, 'range', [10 0]), fout, frules), inv, 'inputs(1)'
 'ml_fuzzy_system', 'range three values', @() ml_fuzzy_system(setfield(fin, 'range', [0 5 10]), fout, frules), inv, 'inputs(1).range'
 'ml_fuzzy_system', 'terms two columns', @() ml_fuzzy_system(setfield(fin, 'terms', {'poor', 'triangle'}), fout, frules), inv, 'inputs(1).terms'
 'ml_fuzzy_system', 'term kind unknown', @() ml_fuzzy_system(setfield(fin, 'terms', {'poor', 'blob', [0 5]}), fout, frules), inv, 'kind'
 'ml_fuzzy_system', 'triangle not ordered', @() ml_fuzzy_system(fin, setfield(fout, 'terms', {'low', 'triangle', [10 5 0]}), 'if service is poor then tip is low'), inv, 'params'
 'ml_fuzzy_system', 'triangle two params', @() ml_fuzzy_system(fin, setfield(fout, 'terms', {'low', 'triangle', [0 5]}), 'if service is poor then tip is low'), inv, 'params'
 'ml_fuzzy_system', 'term params NaN', @() ml_fuzzy_system(fin, setfield(fout, 'terms', {'low', 'triangle', [0 NaN 10]}), 'if service is poor then tip is low'), inv, 'params'
 'ml_fuzzy_system', 'duplicate variable', @() ml_fuzzy_system([fin fin], fout, frules), inv, 'inputs(2)'
 'ml_fuzzy_system', 'name field missing', @() ml_fuzzy_system(rmfield(fin, 'name'), fout, frules), inv, 'inputs(1)'
 'ml_fuzzy_system', 'no outputs', @() ml_fuzzy_system(fin, [], 'if service is poor then tip is low'), inv, 'rules'
 'ml_fuzzy_to_fll', 'fs without fll', @() ml_fuzzy_to_fll(rmfield(fs, 'fll')), inv, 'fs'
 'ml_fuzzy_correction_unit', 'an argument', @() ml_fuzzy_correction_unit(1), {inv, 'Octave:invalid-fun-call'}, ''
 'ml_lcp_lemke', 'M not square', @() ml_lcp_lemke([1 2 3; 4 5 6], [1; 1]), inv, 'M'
 'ml_lcp_lemke', 'q size differs from M', @() ml_lcp_lemke([2 1; 1 2], [1; 1; 1]), inv, 'q'
 'ml_lcp_lemke', 'M NaN', @() ml_lcp_lemke([NaN 1; 1 2], [1; 1]), inv, 'M'
 'ml_lcp_lemke', 'q Inf', @() ml_lcp_lemke([2 1; 1 2], [Inf; 1]), inv, 'q'
 'ml_lcp_lemke', 'M empty', @() ml_lcp_lemke([], []), inv, 'M'
 'ml_lcp_lemke', 'q matrix', @() ml_lcp_lemke([2 1; 1 2], [1 1; 1 1]), inv, 'q'
 'ml_lcp_lemke', 'max_pivots zero', @() ml_lcp_lemke([2 1; 1 2], [1; 1], 'max_pivots', 0), inv, 'max_pivots'
 'ml_lcp_pgs', 'M not square', @() ml_lcp_pgs([1 2 3; 4 5 6], [1; 1]), inv, 'M'
 'ml_lcp_pgs', 'q size differs from M', @() ml_lcp_pgs([2 1; 1 2], [1; 1; 1]), inv, 'q'
 'ml_lcp_pgs', 'zero diagonal', @() ml_lcp_pgs([0 1; 1 2], [-1; -1]), inv, 'M'
 'ml_lcp_pgs', 'omega 2', @() ml_lcp_pgs([2 1; 1 2], [1; 1], 'omega', 2), inv, 'omega'
 'ml_lcp_pgs', 'M NaN', @() ml_lcp_pgs([NaN 1; 1 2], [1; 1]), inv, 'M'
 'ml_lcp_enum', 'M not square', @() ml_lcp_enum([1 2 3; 4 5 6], [1; 1]), inv, 'M'
 'ml_lcp_enum', 'q size differs from M', @() ml_lcp_enum([2 1; 1 2], [1; 1; 1]), inv, 'q'
 'ml_lcp_enum', 'too large', @() ml_lcp_enum(eye(40), ones(40, 1)), inv, 'M'
 'ml_lcp_enum', 'M NaN', @() ml_lcp_enum([NaN 1; 1 2], [1; 1]), inv, 'M'
 'ml_point_robot', 'polygons not a cell', @() ml_point_robot(floor_poly, []), inv, 'polygons'
 'ml_point_robot', 'polygon NaN', @() ml_point_robot({[NaN 0; 1 0; 1 1]}, []), inv, 'polygons'
 'ml_point_robot', 'polygon two vertices', @() ml_point_robot({[0 0; 1 0]}, []), inv, 'polygons'
 'ml_point_robot', 'polygon three columns', @() ml_point_robot({[0 0 0; 1 0 0; 1 1 0]}, []), inv, 'polygons'
 'ml_point_robot', 'polygon not convex', @() ml_point_robot({[0 0; 2 0; 1 0.2; 2 2; 0 2]}, []), inv, 'polygons'
 'ml_point_robot', 'circle negative radius', @() ml_point_robot({}, [0 0 -1]), inv, 'circles'
 'ml_point_robot', 'circles two columns', @() ml_point_robot({}, [0 0]), inv, 'circles'
 'ml_point_robot', 'zero mass', @() ml_point_robot({}, [], 'mass', 0), inv, 'mass'
 'ml_two_link_dynamics', 'negative link length', @() ml_two_link_dynamics([], 'l1', -1), inv, 'l1'
 'ml_two_link_dynamics', 'circles two columns', @() ml_two_link_dynamics([1 1]), inv, 'circles'
 'ml_complementarity_step', 'q three values', @() ml_complementarity_step(probot, [0 0.015 0], [0 -1]), inv, 'q'
 'ml_complementarity_step', 'robot kind unknown', @() ml_complementarity_step(setfield(probot, 'kind', 'tank'), [0 0.015], [0 -1]), inv, 'robot'
 'ml_complementarity_step', 'u wrong size', @() ml_complementarity_step(probot, [0 0.015], [0 -1], 'u', [1 1 1]), inv, 'u'
 'ml_complementarity_step', 'lcp unknown', @() ml_complementarity_step(probot, [0 0.015], [0 -1], 'lcp', 'simplex'), inv, 'lcp'
 'ml_complementarity_step', 'Kp wrong size', @() ml_complementarity_step(probot, [0 0.015], [0 -1], 'q_goal', [1 1], 'Kp', eye(3)), inv, 'Kp'
 'ml_propagate', 'negative duration', @() ml_propagate(probot, [0 0.5], [0 0], 'duration', -1), inv, 'duration'
 'ml_propagate', 'method unknown', @() ml_propagate(probot, [0 0.5], [0 0], 'method', 'rk4'), inv, 'method'
 'ml_propagate', 'h zero', @() ml_propagate(probot, [0 0.5], [0 0], 'h', 0), inv, 'h'
 'ml_kino_rrt', 'start wrong size', @() ml_kino_rrt(dyn, [0 0], [0.5 0.3 0 0]), inv, 'start'
 'ml_kino_rrt', 'start inside an obstacle', @() ml_kino_rrt(probot, [2 1 0 0], [0 1 0 0], 'max_nodes', 5), inv, 'start'
 'ml_kino_rrt', 'goal inside an obstacle', @() ml_kino_rrt(probot, [0 1 0 0], [2 1 0 0], 'max_nodes', 5), inv, 'goal'
 'ml_kino_rrt', 'lower above upper', @() ml_kino_rrt(probot, [0 1 0 0], [1 1 0 0], 'lower', [1 1 1 1], 'upper', [0 0 0 0]), inv, 'lower'
 'ml_kino_rrt', 'propagation unknown', @() ml_kino_rrt(probot, [0 1 0 0], [1 1 0 0], 'propagation', 'magic'), inv, 'propagation'
 'ml_kino_rrt', 'goal_bias above 1', @() ml_kino_rrt(probot, [0 1 0 0], [1 1 0 0], 'goal_bias', 2), inv, 'goal_bias'
 'ml_kino_rrt', 'Kp wrong size', @() ml_kino_rrt(probot, [0 1 0 0], [1 1 0 0], 'Kp', eye(3)), inv, 'Kp'
 'ml_kino_rrt', 'input_set unknown', @() ml_kino_rrt(probot, [0 1 0 0], [1 1 0 0], 'input_set', 'all'), inv, 'input_set'
 'ml_kino_rrt', 'input_signs not +-1', @() ml_kino_rrt(probot, [0 1 0 0], [1 1 0 0], 'input_signs', [1 0]), inv, 'input_signs'
 'ml_level_expansion', 'stuck_rule unknown', @() ml_level_expansion(dyn, [0.2 0.3 0 0], [0.5 0.3 0 0], 'stuck_rule', 'keep'), inv, 'stuck_rule'
 'ml_level_expansion', 'start wrong size', @() ml_level_expansion(dyn, [0 0], [0.5 0.3 0 0]), inv, 'start'
 'ml_level_expansion', 'zero max_levels', @() ml_level_expansion(dyn, [0.2 0.3 0 0], [0.5 0.3 0 0], 'max_levels', 0), inv, 'max_levels'
 'ml_level_expansion', 'start inside an obstacle', @() ml_level_expansion(probot, [2 1 0 0], [0 1 0 0]), inv, 'start'
 'ml_p004_example', 'example 3', @() ml_p004_example(3), inv, 'n'
 'ml_p004_example', 'example 1.5', @() ml_p004_example(1.5), inv, 'n'
 'ml_p004_example', 'unknown variant', @() ml_p004_example(2, 'closed'), inv, 'variant'
 'ml_p000_case', 'unknown case', @() ml_p000_case('3dof', 'static', 'IX'), inv, 'case'
 'ml_p000_case', 'unknown dof', @() ml_p000_case('5dof', 'static', 'I'), inv, 'dof'
 'ml_p000_case', 'unknown mode', @() ml_p000_case('3dof', 'moving', 'I'), inv, 'case'
 'ml_plan_fugatp', 'goal out of reach', @() ml_plan_fugatp(c3.cell, setfield(c3, 'goal_a', [5 0])), inv, 'goal_a'
 'ml_plan_fugatp', 'start_a wrong size', @() ml_plan_fugatp(c3.cell, setfield(c3, 'start_a', [0 0])), inv, 'start_a'
 'ml_plan_fugatp', 'mode unknown', @() ml_plan_fugatp(c3.cell, setfield(c3, 'mode', 'sideways')), inv, 'mode'
 'ml_plan_fugatp', 'case missing goal_b', @() ml_plan_fugatp(c3.cell, rmfield(c3, 'goal_b')), inv, 'case'
 'ml_plan_fugatp', 'case not a struct', @() ml_plan_fugatp(c3.cell, 5), inv, 'case'
 'ml_plan_fugatp', 'start_b NaN', @() ml_plan_fugatp(c3.cell, setfield(c3, 'start_b', [NaN 0 0])), inv, 'start_b'
 'ml_plan_fugatp', 'dq_max 0 (unset is the default)', @() ml_plan_fugatp(c3.cell, c3, 'dq_max', 0), inv, 'dq_max'
 'ml_plan_fugatp', 'r not below s', @() ml_plan_fugatp(c3.cell, c3, 'r', 0.6), inv, 'r'
 'ml_two_arm_cell', 'arm_b not a struct', @() ml_two_arm_cell(arm3, 5), inv, 'arm_b'
 'ml_fugatp_fitness', 'negative lambda_ext', @() ml_fugatp_fitness(arm3, [0 0 0], [2.1 0], -1), inv, 'lambda_ext'
 'ml_fugatp_fitness', 'q wrong size', @() ml_fugatp_fitness(arm3, [0 0], [2.1 0]), inv, 'q'
 'ml_fugatp_link_apf', 'q_other wrong size', @() ml_fugatp_link_apf(arm3, [0 0 0], armb3, [0 0]), inv, 'q_other'
 'ml_fugatp_correction', 'q wrong size', @() ml_fugatp_correction(arm3, [0 0], [1.9 -0.5], 2.0, armb3, [0 0 0]), inv, 'q'
 'ml_fugatp_correction', 'negative start_error', @() ml_fugatp_correction(arm3, [0 0 0], [1.9 -0.5], -2.0, armb3, [0 0 0]), inv, 'start_error'
 'ml_mecanum', 'zero radius', @() ml_mecanum(0), inv, 'r'
 'ml_mecanum_forward', 'wheels three values', @() ml_mecanum_forward(base, [1 1 1]), inv, 'wheels'
 'ml_mecanum_forward', 'base.r negative', @() ml_mecanum_forward(setfield(base, 'r', -1), [1 1 1 1]), inv, 'r'
 'ml_mecanum_inverse', 'twist four values', @() ml_mecanum_inverse(base, [1 1 1 1]), inv, 'twist'
 'ml_follow_path', 'path three columns', @() ml_follow_path([0 0 0; 1 1 1]), inv, 'path'
 'ml_follow_path', 'zero dt', @() ml_follow_path([0 0; 1 0], 'dt', 0), inv, 'dt'
 'ml_lidar', 'range_min above range_max', @() ml_lidar('range_min', 5, 'range_max', 1), inv, 'range_max'
 'ml_lidar', 'negative noise', @() ml_lidar('noise_sigma', -1), inv, 'noise_sigma'
 'ml_lidar_scan', 'pose two values', @() ml_lidar_scan(lidar, nav, [0.5 0.5]), inv, 'pose'
 'ml_lidar_scan', 'lidar.fov zero', @() ml_lidar_scan(setfield(lidar, 'fov', 0), nav, [0.5 0.5 0]), inv, 'fov'
 'ml_navigate', 'maps of different size', @() ml_navigate(nav, ml_grid_map(false(5), 0.05), [0.1 0.1], [0.2 0.2]), inv, 'known'
 'ml_navigate', 'planner unknown', @() ml_navigate(nav, nav, [0.3 0.5], [1.7 0.5], 'planner', 'dstar'), inv, 'planner'
 'ml_navigate', 'lidar not a struct', @() ml_navigate(nav, nav, [0.3 0.5], [1.7 0.5], 'lidar', 5), inv, 'lidar'
 'ml_contour_lines', 'Z wrong size', @() ml_contour_lines(1:3, 1:4, ones(3, 3), 0.5), inv, 'Z'
 'ml_contour_lines', 'xs not increasing', @() ml_contour_lines([3 2 1], 1:3, ones(3), 0.5), inv, 'xs'
 'ml_contour_lines', 'level NaN', @() ml_contour_lines(1:3, 1:3, ones(3), NaN), inv, 'level'
 'ml_contour_lines', 'Z char', @() ml_contour_lines(1:3, 1:3, 'abc', 0.5), inv, 'Z'
 'ml_contour_lines', 'one sample', @() ml_contour_lines(1, 1, 1, 0.5), inv, 'xs'
 'ml_fuzzy_system', 'term name a number', @() ml_fuzzy_system(setfield(fin, 'terms', {5, 'triangle', [0 5 10]}), fout, frules), inv, 'inputs(1).terms'
 'ml_fuzzy_system', 'term params a cell', @() ml_fuzzy_system(setfield(fin, 'terms', {'poor', 'triangle', {0 5 10}}), fout, frules), inv, 'params'
 'ml_fuzzy_system', 'inputs a number', @() ml_fuzzy_system(5, fout, frules), inv, 'inputs'
 'ml_fuzzy_system', 'name with a newline', @() ml_fuzzy_system(fin, fout, frules, 'name', sprintf('a\nb')), inv, 'name'
 'ml_point_robot', 'polygon a cell of cells', @() ml_point_robot({{floor_poly}}, []), inv, 'polygons'
 'ml_point_robot', 'polygon a char', @() ml_point_robot({'abc'}, []), inv, 'polygons'
 'ml_complementarity_step', 'robot.mass negative', @() ml_complementarity_step(setfield(probot, 'mass', -1), [0 0.015], [0 -1]), inv, 'mass'
 'ml_complementarity_step', 'robot.polygons garbage', @() ml_complementarity_step(setfield(probot, 'polygons', 5), [0 0.015], [0 -1]), inv, 'polygons'
 'ml_complementarity_step', 'robot.circles NaN', @() ml_complementarity_step(setfield(probot, 'circles', [NaN 1 1]), [0 0.015], [0 -1]), inv, 'circles'
 'ml_propagate', 'two-link m1 negative', @() ml_propagate(setfield(dyn, 'm1', -1), [0 0], [0 0]), inv, 'm1'
 'ml_navigate', 'lidar struct missing fov', @() ml_navigate(nav, nav, [0.3 0.5], [1.7 0.5], 'lidar', rmfield(lidar, 'fov')), inv, 'lidar'
 'ml_plan_fugatp', 'cell a struct array', @() ml_plan_fugatp([c3.cell c3.cell], c3), inv, 'cell'
 'ml_plan_fugatp', 'cell.arm_a broken', @() ml_plan_fugatp(setfield(c3.cell, 'arm_a', 5), c3), inv, 'arm_a'
 'ml_cost_evaluate', 'c.map broken', @() ml_cost_evaluate(setfield(cost8, 'map', 5), [2 3 4 5]), inv, 'c.map'
 'ml_ga', 'handle returns a matrix', @() ml_ga(@(X) [X; X], [0 0], [1 1], 'generations', 1), inv, 'cost'
 'ml_ga', 'handle returns complex', @() ml_ga(@(X) sum(X, 1) + 1i, [0 0], [1 1], 'generations', 1), inv, 'cost'
 'ml_ga', 'handle returns nothing', @() ml_ga(@(X) disp(''), [0 0], [1 1], 'generations', 1), {inv, 'motionlab:runtimeError'}, 'cost'
 'ml_emcoa', 'handle errors', @() ml_emcoa(@(X) undefined_thing_here(X), [0 0], [1 1], 'max_iterations', 1), 'motionlab:runtimeError', 'cost'
 'ml_lcp_lemke', 'M 3-D', @() ml_lcp_lemke(ones(2, 2, 2), [1; 1]), inv, 'M'
 'ml_lcp_lemke', 'M logical', @() ml_lcp_lemke(true(2), [1; 1]), inv, 'M'
 'ml_lcp_pgs', 'q empty', @() ml_lcp_pgs([2 1; 1 2], []), inv, 'q'
 'ml_plot_path', 'P empty', @() ml_plot_path([]), inv, 'P'
 'ml_plot_path', 'P three columns', @() ml_plot_path([0 0 0; 1 1 1]), inv, 'P'
 'ml_plot_path', 'P cell with a bad path', @() ml_plot_path({[0 0; 1 1], [1 2 3]}), inv, 'P{2}'
 'ml_plot_path', 'P struct without path', @() ml_plot_path(struct('x', 1)), inv, 'P'
 'ml_plot_path', 'P.path NaN', @() ml_plot_path(struct('path', [0 0; NaN 1])), inv, 'P.path'
 'ml_plot_path', 'field and map', @() ml_plot_path([0 0; 1 1], 'field', fld, 'map', m5), inv, 'map'
 'ml_plot_path', 'field not a field', @() ml_plot_path([0 0; 1 1], 'field', 5), inv, 'field'
 'ml_plot_path', 'map not a map', @() ml_plot_path([0 0; 1 1], 'map', struct('a', 1)), inv, 'map'
 'ml_plot_path', 'labels count', @() ml_plot_path([0 0; 1 1], 'labels', {'a', 'b'}), inv, 'labels'
 'ml_plot_path', 'file in a missing folder', @() ml_plot_path([0 0; 1 1], fullfile(d, 'no', 'x.png')), inv, 'file'
 'ml_plot_arm', 'arm a string', @() ml_plot_arm('abc', [0 0]), inv, 'arm'
 'ml_plot_arm', 'arm struct missing lengths', @() ml_plot_arm(rmfield(arm2, 'lengths'), [0 0]), inv, 'arm'
 'ml_plot_arm', 'arm negative length', @() ml_plot_arm([1 -1], [0 0]), inv, 'lengths'
 'ml_plot_arm', 'Q empty', @() ml_plot_arm(arm2, zeros(0, 2)), inv, 'Q'
 'ml_plot_arm', 'obstacles four columns', @() ml_plot_arm(arm2, [0 0], 'obstacles', [1 1 1 1]), inv, 'obstacles'
 'ml_plot_arm', 'obstacles negative radius', @() ml_plot_arm(arm2, [0 0], 'obstacles', [1 1 -1]), inv, 'obstacles'
 'ml_plot_arm', 'obstacles NaN', @() ml_plot_arm(arm2, [0 0], 'obstacles', [1 NaN]), inv, 'obstacles'
 'ml_plot_field', 'file wrong suffix', @() ml_plot_field(fld, 'x.jpg'), inv, 'file'
 'ml_plot_field', 'file a number', @() ml_plot_field(fld, 5), inv, 'file'
 'ml_plot_field', 'file in a missing folder', @() ml_plot_field(fld, fullfile(d, 'no', 'x.svg')), inv, 'file'
 'ml_plot_field', 'levels NaN', @() ml_plot_field(fld, 'levels', [1 NaN]), inv, 'levels'
 'ml_plot_field', 'levels zero', @() ml_plot_field(fld, 'levels', 0), inv, 'levels'
 'ml_plot_field', 'cap below the field', @() ml_plot_field(fld, 'cap', -1), inv, 'cap'
 'ml_plot_field', 'dpi with SVG', @() ml_plot_field(fld, fullfile(d, 'x.svg'), 'dpi', 200), inv, 'dpi'
 'ml_plot_field', 'size fractional', @() ml_plot_field(fld, 'size', [64.5 48]), inv, 'size'
 'ml_plot_field', 'xlim crossed', @() ml_plot_field(fld, 'xlim', [5 1]), inv, 'xlim'
 'ml_plot_field', 'path cell with a bad path', @() ml_plot_field(fld, 'path', {[0 0; 1 1], 5}), inv, 'path{2}'
 'ml_plot_field', 'line field missing s', @() ml_plot_field(rmfield(lf, 's')), inv, 'f'
 'ml_plot_quiver', 'option name as file', @() ml_plot_quiver(fld, 'title'), inv, 'options'
 'ml_plot_map', 'path three columns', @() ml_plot_map(m5, 'path', [1 2 3]), inv, 'path'
 'ml_plot_map', 'labels without paths', @() ml_plot_map(m5, 'labels', 'a'), inv, 'labels'
 'MlGridMap', 'struct without occupied', @() MlGridMap(rmfield(m5, 'occupied')), inv, 'm'
 'MlGridMap', 'missing file', @() MlGridMap(fullfile(d, 'missing.yaml')), inv, 'path'
 'MlGridMap', 'a fuzzy object given as the map', @() ml_astar(MlFuzzySystem(fs), [0.5 0.5], [4.5 2.5]), inv, 'm'
 'MlGridMap', 'a deleted map', @() ml_map_clearance(hostile_deleted(MlGridMap(occ, 1))), inv, 'm'
 'MlGridMap', 'a bare MlObject as the map', @() ml_map_clearance(MlObject()), inv, 'm'
 'MlGridMap', 'inflate negative', @() MlGridMap(occ, 1).astar([0.5 0.5], [4.5 0.5], 'inflate', -1), inv, 'inflate'
 'MlGridMap', 'inflate method NaN', @() MlGridMap(occ, 1).inflate(NaN), inv, 'radius'
 'MlPotentialField', 'struct without goal', @() MlPotentialField(rmfield(fld, 'goal')), inv, 'f'
 'MlPotentialField', 'a map object as the field', @() ml_field_potential(MlGridMap(occ, 1), [0 0]), inv, 'f'
 'MlLineObstacleField', 'struct with NaN goal', @() MlLineObstacleField(setfield(lf, 'goal', [NaN 0])), inv, 'goal'
 'MlFuzzySystem', 'struct without fll', @() MlFuzzySystem(rmfield(fs, 'fll')), inv, 'fs'
 'MlFuzzySystem', 'X wrong width', @() MlFuzzySystem(fs).evaluate([1 2]), inv, 'X'
 'MlFuzzySystem', 'a deleted system', @() ml_fuzzy_evaluate(hostile_deleted(MlFuzzySystem(fs)), [1 0.8 0.5]), inv, 'fs'
 'MlOptimizer', 'kind unknown', @() MlOptimizer('pso', [0 0], [1 1]), inv, 'kind'
 'MlOptimizer', 'run seed negative', @() MlEMCOA([0 0], [1 1], 'max_iterations', 1).run('sphere', -1), inv, 'seed'
 'MlOptimizer', 'run seed fraction', @() MlGA([0 0], [1 1], 'generations', 1).run('sphere', 0.5), inv, 'seed'
 'MlOptimizer', 'run cost unknown', @() MlCOA([0 0], [1 1], 'max_iterations', 1).run('nosuch'), inv, 'cost'
 'MlOptimizer', 'run cost a number', @() MlMCOA([0 0], [1 1], 'max_iterations', 1).run(5), inv, 'cost'
 'MlOptimizer', 'run cost handle errors', @() MlGA([0 0], [1 1], 'generations', 1).run(@(X) undefined_thing_here(X)), 'motionlab:runtimeError', 'cost'
 'MlOptimizer', 'a map object as the optimiser', @() motionlab_mex('optimizer_run', MlGridMap(occ, 1), 'sphere'), inv, 'opt'
 'MlObject', 'delete twice through the MEX', @() hostile_delete_twice(MlGridMap(occ, 1)), inv, 'h'
 'MlObject', 'stale handle', @() motionlab_mex('object_delete', [0 0] + 1), inv, 'h'
 'MlObject', 'handle a string', @() motionlab_mex('object_delete', 'abc'), inv, 'h'
};

% ---- exact messages: the core's text (the Python ValueError is the same) with
% element indices counted from 1 (lengths(2) is Python's lengths[1])
X = {
 @() ml_arm_fk(arm2, [0 0 0]), 'q: expected 2 values, got 3'
 @() ml_arm_fk(arm2, [NaN 0]), 'q: must contain only finite values (found NaN or inf)'
 @() ml_planar_arm([1 -1]), 'lengths: every link length must be positive (lengths(2) = -1)'
 @() ml_lcp_lemke([1 2 3; 4 5 6], [1; 1]), 'M: must be square, got (2, 3)'
 @() ml_lcp_lemke([2 1; 1 2], [1; 1; 1]), 'q: expected 2 values, got 3'
 @() ml_grid_map_load('/nonexistent/x.yaml'), 'path: cannot open map YAML ''/nonexistent/x.yaml'''
 @() ml_cubic_spline([0 2 1], [0 0.5 1.2]'), 't_nodes: must be strictly increasing (entry 3)'
 @() ml_fuzzy_from_fll('hello world'), 'fll: line 1: expected ''key: value'', got ''hello world'''
};

% ---- run ------------------------------------------------------------------
% the ml_* wrappers and the handle classes (Ml*.m, whose constructors are checked)
wrappers = [dir(fullfile(inst, 'ml_*.m')); dir(fullfile(inst, 'Ml*.m'))];
names = cellfun(@(s) s(1:end - 2), {wrappers.name}, 'UniformOutput', false);
failures = {};
missing = setdiff(names, T(:, 1));
for i = 1:numel(missing)
  failures{end + 1} = sprintf('%s: no entry in the hostile table', missing{i});
end
stale = setdiff(T(:, 1), names);
for i = 1:numel(stale)
  failures{end + 1} = sprintf('%s: in the hostile table but no wrapper file', stale{i});
end

ncases = 0;
for i = 1:size(T, 1)
  name = T{i, 1}; args = T{i, 2};
  fn = str2func(name);
  % Smoke: the good call works.
  try
    fn(args{:});
  catch err
    failures{end + 1} = sprintf('%s: good call failed: %s (%s)', name, err.message, err.identifier);
  end
  text = fileread(fullfile(inst, [name '.m']));
  first = strtok(text, sprintf('\n'));
  if strncmp(first, 'classdef', 8)   % a class: its constructor's signature
    first = regexp(text, ['function obj = ' name '\([^)]*\)'], 'match', 'once');
  end
  takes_options = ~isempty(strfind(first, 'varargin'));
  cases = hostile_mutations(fn, args, T{i, 3}, T{i, 4}, T{i, 5}, takes_options);
  for k = 1:size(cases, 1)
    ncases = ncases + 1;
    msg = hostile_check(cases{k, 2}, cases{k, 3}, cases{k, 4});
    if ~isempty(msg)
      failures{end + 1} = sprintf('%s [%s]: %s', name, cases{k, 1}, msg);
    end
  end
end
for k = 1:size(X, 1)
  ncases = ncases + 1;
  try
    X{k, 1}();
    failures{end + 1} = sprintf('exact message %d: no error raised', k);
  catch err
    if ~strcmp(err.message, X{k, 2}) || ~strcmp(err.identifier, inv)
      failures{end + 1} = sprintf('exact message %d: got "%s" (%s), wanted "%s"', k, err.message, err.identifier, X{k, 2});
    end
  end
end
for k = 1:size(E, 1)
  ncases = ncases + 1;
  msg = hostile_check(E{k, 3}, E{k, 4}, E{k, 5});
  if ~isempty(msg)
    failures{end + 1} = sprintf('%s [%s]: %s', E{k, 1}, E{k, 2}, msg);
  end
end
confirm_recursive_rmdir(false, 'local');
rmdir(d, 's');

printf('test_hostile: %d wrappers, %d hostile cases, %d failures\n', size(T, 1), ncases, numel(failures));
if ~isempty(failures)
  printf('  %s\n', failures{:});
  error('test_hostile: %d of %d hostile cases failed', numel(failures), ncases);
end
