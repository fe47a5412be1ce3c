function [P, q] = ml_cspace_potential(arm, f, varargin)
% ML_CSPACE_POTENTIAL  Line-obstacle potential over the 2-dof C-space.
%   [P, q] = ml_cspace_potential(arm, f)
%   [P, q] = ml_cspace_potential(arm, f, 'resolution', n, 'samples_per_link', S)
%   (defaults and ranges: table cspace_potential of docs/options.md)
%
%   For every configuration (cell centres q, see ml_cspace_axis) the largest
%   repulsive Po of the field f (ml_line_obstacle_field) over
%   'samples_per_link' evenly spaced points of each link, ends included;
%   S = 0 uses the exact link-segment distance instead.
%   P is n x n with rows q2 and columns q1.
%
%   Example:
%     arm = ml_planar_arm([1 1]);
%     f = ml_line_obstacle_field([1.2 -1.0 1.2 -0.4], [1.7 0.5], 's', 0.25, 'r', 0.05, 'beta', 4, 'm', 40);
%     [P, q] = ml_cspace_potential(arm, f, 'resolution', 128);
%     graphics_toolkit('gnuplot'); h = figure('visible', 'off');
%     imagesc(q, q, P); axis xy; print(h, 'cspace_potential.png', '-dpngcairo');
  if nargin < 2  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_cspace_potential: not enough input arguments (%d given, 2 needed); usage: [P, q] = ml_cspace_potential(arm, f)', nargin);
  end
  [P, q] = motionlab_mex('cspace_potential', arm, f, varargin{:});
end

%!test
%! % a segment through the base: each configuration's largest Po is at the base point,
%! % DO = 0, so Po = beta (s - r) + m r = 4*0.2 + 40*0.05 everywhere
%! arm = ml_planar_arm([1 1]);
%! f = ml_line_obstacle_field([0 -0.5 0 0.5], [1.7 0.5], 's', 0.25, 'r', 0.05, 'beta', 4, 'm', 40);
%! [P, q] = ml_cspace_potential(arm, f, 'resolution', 16);
%! assert (size (P), [16 16]);
%! assert (P, 2.8 * ones (16), 1e-12);
%! % far from every configuration's links: no repulsion
%! g = ml_line_obstacle_field([5 5 5 6], [1.7 0.5], 's', 0.25, 'r', 0.05, 'beta', 4, 'm', 40);
%! assert (ml_cspace_potential (arm, g, 'resolution', 16), zeros (16));
%!error id=motionlab:invalidArgument ml_cspace_potential (ml_planar_arm ([1 1]), ml_line_obstacle_field ([], [0 0]), 'resolution', -2)
%!error <^resolution:> ml_cspace_potential (ml_planar_arm ([1 1]), ml_line_obstacle_field ([], [0 0]), 'resolution', -2)
%!error <ml_cspace_potential: not enough input arguments> ml_cspace_potential ()
