% Octave tests of the objects that live (MlGridMap, MlFuzzySystem,
% MlPotentialField, MlLineObstacleField, MlCOA/MlMCOA/MlEMCOA/MlGA): each
% gives the per-call function's result (the same seed, the same run); a map
% object computes its clearance and inflation once and reuses them (seen in
% its cache counters); freed, stale and wrong-type handles and bad
% constructor arguments are motionlab:invalidArgument errors naming the
% argument.
inv = 'motionlab:invalidArgument';
n0 = motionlab_mex('objects');

% ---- the map: the same results as the struct, the clearance computed once
occ = false(40, 60); occ(10:30, 28:32) = true; occ(1:6, 45) = true;
s = ml_grid_map(occ, 0.1, [-1 0.5]);
m = MlGridMap(occ, 0.1, [-1 0.5]);
assert(isequal(m.to_struct(), s));
assert(isequal([m.width m.height m.resolution], [60 40 0.1]) && isequal(m.origin, [-1 0.5]));
i0 = m.cache_info();
assert(~i0.has_clearance_cache && i0.clearance_computations == 0 && i0.inflations == 0);
starts = [-0.75 2.55; -0.75 0.75; -0.5 4.2];
goal = [4.75 2.55];
for k = 1:size(starts, 1)
  for variant = {'costmap', 'length'}
    a = ml_astar(s, starts(k, :), goal, 'variant', variant{1}, 'inflate', 0.15);
    b = ml_astar(m, starts(k, :), goal, 'variant', variant{1}, 'inflate', 0.15);
    assert(isequal(a, b), 'astar on the object differs from the struct (start %d, %s)', k, variant{1});
    assert(strcmp(b.status, 'reached'));
  end
end
% no inflation, and an r_o/gamma costmap: still the struct's result
assert(isequal(m.astar(starts(1, :), goal), ml_astar(s, starts(1, :), goal)));
assert(isequal(m.astar(starts(2, :), goal, 'variant', 'costmap', 'r_o', 0.3, 'gamma', 2), ...
               ml_astar(s, starts(2, :), goal, 'variant', 'costmap', 'r_o', 0.3, 'gamma', 2)));
% Six costmap plans: one distance transform; six inflated plans at one radius: one inflation.
info = m.cache_info();
assert(info.has_clearance_cache);
assert(info.clearance_computations == 1, 'clearance computed %d times', info.clearance_computations);
assert(info.inflations == 1 && info.cached_inflations == 1);
D = m.clearance();
assert(isequal(D, ml_map_clearance(s)));
assert(m.cache_info().clearance_computations == 1);
% by hand: a cell next to the wall (row 20, column 27) is one cell, 0.1 m, from it
assert(abs(D(20, 27) - 0.1) < 1e-12 && D(20, 30) == 0);
% a second radius is a second inflation; the first stays cached
r2 = m.astar(starts(1, :), goal, 'inflate', 0.25);
assert(isequal(r2, ml_astar(s, starts(1, :), goal, 'inflate', 0.25)));
m.astar(starts(2, :), goal, 'inflate', 0.15);
info = m.cache_info();
assert(info.inflations == 2 && info.cached_inflations == 2);
% the other functions that take the map struct take the object
P = [0 1; 2.05 2.55; 4 4.4; 10 10];
assert(isequal(ml_map_is_occupied(m, P), ml_map_is_occupied(s, P)));
assert(isequal(m.to_cell(P(1:3, :)), ml_map_to_cell(s, P(1:3, :))));
assert(isequal(m.to_world([1 1; 20 30]), ml_map_to_world(s, [1 1; 20 30])));
assert(isequal(m.polyline_collides([-0.75 2.55; 4.75 2.55]), true));
assert(isequal(ml_map_inflate(m, 0.15), ml_map_inflate(s, 0.15)));
assert(isequal(m.inflate(0.15).to_struct(), ml_map_inflate(s, 0.15)));
c1 = ml_via_point_cost(m, starts(1, :), goal, 'k', 3);
c2 = ml_via_point_cost(s, starts(1, :), goal, 'k', 3);
assert(isequal(c1, c2));
Xc = [0 1 2 2 3 3; 1 2 1 3 4 2];
assert(isequal(ml_cost_evaluate(setfield(c2, 'map', m), Xc), ml_cost_evaluate(c2, Xc)));   % c.map may be the object
lid = ml_lidar('noise_sigma', 0.01, 'seed', 5);
assert(isequal(ml_lidar_scan(lid, m, [0 2.5 0.3]), ml_lidar_scan(lid, s, [0 2.5 0.3])));
nav_s = ml_grid_map(false(20, 40), 0.05);
nav_m = MlGridMap(nav_s);
% (planning_time and the log's cpu_time are measured times, which differ between any two runs)
untimed = @(r) setfield(rmfield(r, 'planning_time'), 'log', rmfield(r.log, 'cpu_time'));
assert(isequal(untimed(ml_navigate(nav_m, nav_m, [0.3 0.5], [1.7 0.5], 'seed', 2)), ...
               untimed(ml_navigate(nav_s, nav_s, [0.3 0.5], [1.7 0.5], 'seed', 2))));
f = fullfile(tempdir, sprintf('ml_objects_%d.yaml', getpid()));
m.save(f);
assert(isequal(MlGridMap(f).to_struct(), ml_grid_map_load(f)));
delete(f); delete(strrep(f, '.yaml', '.pgm'));
if any(strcmp(motionlab_mex('commands'), 'plot_map'))
  assert(isequal(ml_plot_map(m, 'size', [160 120]), ml_plot_map(s, 'size', [160 120])));
  assert(isequal(ml_plot_path(r2, 'map', m, 'size', [160 120]), ml_plot_path(r2, 'map', s, 'size', [160 120])));
end

% ---- fields -----------------------------------------------------------
fs_ = ml_potential_field([100 100], [30 10; 30 50; 50 10], 'eta', 2e5, 'rho0', 80);
fo = MlPotentialField(fs_);
Q = [3 4; 20 20; 60 40; 99 99];
assert(isequal(fo.potential(Q), ml_field_potential(fs_, Q)));
assert(isequal(fo.force(Q, 'part', 'repulsive'), ml_field_force(fs_, Q, 'part', 'repulsive')));
[U1, X1, Y1] = fo.grid(0:10:100, 0:20:100);
[U2, X2, Y2] = ml_field_grid(fs_, 0:10:100, 0:20:100);
assert(isequal({U1, X1, Y1}, {U2, X2, Y2}));
assert(isequal(fo.plan([0 0]), ml_plan_gradient(fs_, [0 0])));
arm = ml_planar_arm([60 60], [100 0], 0);
assert(isequal(ml_plan_arm_trajectory(arm, fo, [0 0], 'n_nodes', 5), ml_plan_arm_trajectory(arm, fs_, [0 0], 'n_nodes', 5)));
lfs = ml_line_obstacle_field([1.2 -1.0 1.2 -0.4], [1.7 0.5]);
lfo = MlLineObstacleField(lfs);
assert(isequal(lfo.grid(0:0.5:2, -1:0.5:1), ml_lfield_grid(lfs, 0:0.5:2, -1:0.5:1)));
arm2 = ml_planar_arm([1 1]);
assert(isequal(ml_fitness_space(arm2, lfo, [1.7 0.5], 'resolution', 8), ml_fitness_space(arm2, lfs, [1.7 0.5], 'resolution', 8)));

% ---- the fuzzy system: two live systems, no cache between them --------
cu = ml_fuzzy_correction_unit();
fz = MlFuzzySystem(cu);
X = [1 0.8 0.5; 0 0.5 0.5; -1 0.2 0.9; 0.5 0.5 0.1];
[Y1, F1, A1] = fz.evaluate(X);
[Y2, F2, A2] = ml_fuzzy_evaluate(cu, X);
assert(isequal({Y1, F1, A1}, {Y2, F2, A2}));
assert(abs(Y1(1) - 0.85) < 1e-12 && Y1(2) == 0);   % the wrapper's documented values
other = MlFuzzySystem(ml_fuzzy_system(strrep(cu.fll, 'Engine: ', 'Engine: other_')));
assert(isequal(ml_fuzzy_evaluate(other, X), Y1));
assert(isequal(fz.evaluate(X, 'defuzzifier', 'centroid'), ml_fuzzy_evaluate(cu, X, 'defuzzifier', 'centroid')));
assert(strcmp(fz.to_fll(), cu.fll));

% ---- the optimisers: constructed once, the same seed gives the function's run
lo = -5.12 * ones(1, 3); hi = 5.12 * ones(1, 3);
sphere = @(X) sum(X.^2, 1);
kinds = {@MlCOA, @ml_coa, {'max_iterations', 15}
         @MlMCOA, @ml_mcoa, {'max_iterations', 15}
         @MlEMCOA, @ml_emcoa, {'max_iterations', 15, 'b', 1.5}
         @MlGA, @ml_ga, {'generations', 10, 'population', 16}};
for k = 1:size(kinds, 1)
  o = kinds{k, 1}(lo, hi, kinds{k, 3}{:});
  name = func2str(kinds{k, 2});
  runs = arrayfun(@(sd) o.run('rastrigin', sd), 1:3);
  again = arrayfun(@(sd) o.run('rastrigin', sd), [3 2 1]);
  for sd = 1:3
    ref = kinds{k, 2}('rastrigin', lo, hi, kinds{k, 3}{:}, 'seed', sd);
    assert(isequal(runs(sd), ref), '%s: object run with seed %d differs from the function', name, sd);
    assert(isequal(again(4 - sd), ref), '%s: a later run with seed %d differs', name, sd);
  end
  % a function handle, and the options' seed (0) without one
  assert(isequal(o.run(sphere, 4), kinds{k, 2}(sphere, lo, hi, kinds{k, 3}{:}, 'seed', 4)));
  assert(isequal(o.run(sphere), kinds{k, 2}(sphere, lo, hi, kinds{k, 3}{:})));
  % different seeds give different runs (the seed reaches the optimiser)
  assert(~isequal(runs(1).best, runs(2).best));
end
ov = MlEMCOA(lo, hi, 'max_iterations', 5, 'seed', 11);
assert(isequal(ov.run('sphere'), ml_emcoa('sphere', lo, hi, 'max_iterations', 5, 'seed', 11)));

% ---- life cycle: delete, stale and wrong-type handles --------------------
n1 = motionlab_mex('objects');
t = MlGridMap(false(3), 1);
h = t.handle_;
assert(motionlab_mex('objects') == n1 + 1);
info = motionlab_mex('object_info', t);
assert(strcmp(info.class, 'MlGridMap') && info.live && info.id == h(2));
delete(t);
assert(motionlab_mex('objects') == n1);
delete(t);                                    % the class's second delete does nothing
assert(motionlab_mex('objects') == n1);
ml_assert_error(@() ml_map_clearance(t), inv, 'm: the object was deleted');
ml_assert_error(@() t.astar([0.5 0.5], [2.5 2.5]), inv, 'm: the object was deleted');
ml_assert_error(@() motionlab_mex('object_delete', h), inv, sprintf('h: the object was deleted (handle %d is freed)', h(2)));
assert(~motionlab_mex('object_release', h));  % the quiet form, used by delete
assert(~motionlab_mex('object_info', h).live);
% a raw handle: deleting twice is an error the second time
u = MlPotentialField([1 1], [0 0]);
hu = u.handle_;
motionlab_mex('object_delete', hu);
ml_assert_error(@() motionlab_mex('object_delete', hu), inv, 'h: the object was deleted');
ml_assert_error(@() u.potential([0 1]), inv, 'f: the object was deleted');
clear u;                                      % its delete finds nothing to free: no error
% an optimiser whose native object is freed by its own cost function while
% it runs finishes that run (the MEX holds it until then) and is gone after
og = MlGA([0 0], [1 1], 'generations', 3);
hg = og.handle_;
r = og.run(@(X) sum(X.^2, 1) + 0 * motionlab_mex('object_release', hg), 1);
assert(strcmp(r.status, 'completed') && r.generations == 3);
ml_assert_error(@() og.run('sphere'), inv, 'opt: the object was deleted');
% a handle of another session (another load of the MEX) is stale
ml_assert_error(@() motionlab_mex('object_delete', [h(1) + 1, h(2)]), inv, sprintf('h: stale handle %d', h(2)));
ml_assert_error(@() motionlab_mex('object_delete', [0.5 1]), inv, 'h: is not a motionlab handle');
ml_assert_error(@() motionlab_mex('object_delete', 'abc'), inv, 'h: must be an object');
% wrong type: every argument names itself
ml_assert_error(@() ml_astar(fz, [0.5 0.5], [2.5 2.5]), inv, 'm: is an MlFuzzySystem, expected an MlGridMap');
ml_assert_error(@() ml_fuzzy_evaluate(m, X), inv, 'fs: is an MlGridMap, expected an MlFuzzySystem');
ml_assert_error(@() ml_field_potential(lfo, Q), inv, 'f: is an MlLineObstacleField, expected an MlPotentialField');
ml_assert_error(@() ml_lfield_grid(fo, 0:1, 0:1), inv, 'f: is an MlPotentialField, expected an MlLineObstacleField');
ml_assert_error(@() ml_navigate(nav_m, fo, [0.3 0.5], [1.7 0.5]), inv, 'known: is an MlPotentialField');
ml_assert_error(@() motionlab_mex('optimizer_run', m, 'sphere'), inv, 'opt: is an MlGridMap, expected an MlOptimizer');
ml_assert_error(@() motionlab_mex('map_object_info', ov), inv, 'm: is an MlOptimizer, expected an MlGridMap');
ml_assert_error(@() ml_map_clearance(MlObject()), inv, 'm: the MlObject holds no native object');
% bad constructor arguments name the argument
ml_assert_error(@() MlGridMap(false(3), -1), inv, 'resolution');
ml_assert_error(@() MlGridMap(struct('a', 1)), inv, 'm');
ml_assert_error(@() MlGridMap('/nonexistent/x.yaml'), inv, 'path');
ml_assert_error(@() MlPotentialField([NaN 0], [1 1]), inv, 'goal');
ml_assert_error(@() MlLineObstacleField([1 1 1], [0 0]), inv, 'segments');
ml_assert_error(@() MlFuzzySystem('hello world'), inv, 'fll');
ml_assert_error(@() MlEMCOA([0 0], [1 1], 'b', NaN), inv, 'b');
ml_assert_error(@() MlGA([0 0], [1 1], 'selection', 'best'), inv, 'selection');
ml_assert_error(@() MlCOA([0 0], [1 1 1]), inv, 'upper');
ml_assert_error(@() MlMCOA([0 0], [1 1]).run('sphere', 1.5), inv, 'seed');
ml_assert_error(@() MlOptimizer('pso', [0 0], [1 1]), inv, 'kind');

% Unloading the MEX (clear functions) frees every native object; an object
% kept from before is then a stale handle, and clearing it is quiet.
keep = MlGridMap(false(4), 1);
clear functions;
assert(motionlab_mex('objects') == 0);
ml_assert_error(@() ml_map_clearance(keep), inv, 'm: stale handle');
ml_assert_error(@() ml_astar(m, [0.5 0.5], [2.5 2.5]), inv, 'm: stale handle');
clear keep m fo lfo fz other o ov t nav_m;
fresh = MlGridMap(false(4), 1);
assert(motionlab_mex('objects') == 1 && motionlab_mex('object_info', fresh).live);
clear fresh;
assert(motionlab_mex('objects') == 0);
