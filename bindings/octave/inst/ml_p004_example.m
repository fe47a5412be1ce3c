function ex = ml_p004_example(n, variant)
% ML_P004_EXAMPLE  The two simulation examples of paper 004.
%   ex = ml_p004_example(n)   % n = 1 or 2:
%   ex = ml_p004_example(1)   % point robot in the sawtooth passage
%   ex = ml_p004_example(2)   % 2R arm among three circles, two narrow passages
%   ex = ml_p004_example(2, 'open')   % the earlier scene without the passages
%
%   Returns a struct with fields robot (the struct of ml_point_robot /
%   ml_two_link_dynamics), start, goal (states [q v]), h, eps, Kp, Kd, dt,
%   u_max, input_set, input_signs, stuck_rule, goal_tol, goal_vel_tol, lower, upper (the RRT sampling box) and
%   duration (how long the single PD input is run). The numbers are those
%   of data/p004/examples.yaml (Python: ml.scenarios.p004.example(n)).
%
%   Example:
%     ex = ml_p004_example(1);
%     r = ml_level_expansion(ex.robot, ex.start, ex.goal, 'dt', ex.duration, 'max_levels', 1);
%     ml_plot_path(r.path(:, 1:2), 'p004.png');   % the PD pull slides along the teeth
  if nargin < 1  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_p004_example: not enough input arguments (%d given, 1 needed); usage: ex = ml_p004_example(n)', nargin);
  end
  if nargin < 2
    ex = motionlab_mex('p004_example', n);
  else
    ex = motionlab_mex('p004_example', n, variant);
  end
end

%!test
%! ex = ml_p004_example(1);
%! assert (ex.robot.kind, 'point');
%! assert (size (ex.start), [1 4]);
%! assert (size (ex.goal), [1 4]);
%! % the start and goal states lie outside every obstacle of the passage
%! for k = 1:numel (ex.robot.polygons)
%!   assert (ml_point_polygon_distance (ex.start(1:2), ex.robot.polygons{k}).distance > 0);
%!   assert (ml_point_polygon_distance (ex.goal(1:2), ex.robot.polygons{k}).distance > 0);
%! end
%! ex2 = ml_p004_example(2);
%! assert (ex2.robot.kind, 'two_link');
%! assert (all (ex2.lower < ex2.upper));
%!error id=motionlab:invalidArgument ml_p004_example (3)
%!error <^n:> ml_p004_example (3)
%!error <ml_p004_example: not enough input arguments> ml_p004_example ()
