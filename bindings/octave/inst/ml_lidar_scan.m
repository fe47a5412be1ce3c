function s = ml_lidar_scan(lidar, m, pose)
% ML_LIDAR_SCAN  Scan a grid map with a simulated LiDAR.
%   s = ml_lidar_scan(lidar, m, pose)
%   lidar: struct from ml_lidar; m: grid-map struct (ml_grid_map); pose:
%   [x y heading]. Beam k points at heading - fov/2 + (k-1)*step and is cast
%   cell by cell; its range is where it enters the first occupied cell, Inf
%   when beyond range_max, below range_min or outside the map. Returns a
%   struct: angles, ranges (column vectors), hit (logical), points (h x 2
%   returns) and cells (h x 2, 1-based [row col]). Noise (noise_sigma > 0)
%   is drawn from lidar.seed: the same struct gives the same scan.
%
%   Example:
%     occ = false(40, 40); occ(:, 31:end) = true;        % a wall from x = 1.5 m
%     s = ml_lidar_scan(ml_lidar(), ml_grid_map(occ, 0.05), [0.5 1 0]);
%     s.ranges(342)                                       % about 1.0
%
%   See also ml_lidar, ml_navigate.
  if nargin < 3  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_lidar_scan: not enough input arguments (%d given, 3 needed); usage: s = ml_lidar_scan(lidar, m, pose)', nargin);
  end
  s = motionlab_mex('lidar_scan', lidar, m, pose);
end

%!test
%! % a wall from x = 1.5, the scanner at x = 0.5: a beam at angle a hits at 1 / cos(a)
%! occ = false(40, 40); occ(:, 31:end) = true;
%! s = ml_lidar_scan(ml_lidar(), ml_grid_map(occ, 0.05), [0.5 1 0]);
%! assert (numel (s.ranges), 683);
%! front = abs (s.angles) < pi/6;
%! assert (all (s.hit(front)));
%! assert (s.ranges(front) .* cos (s.angles(front)), ones (nnz (front), 1), 1e-9);
%! assert (rows (s.points), nnz (s.hit));
%!error id=motionlab:invalidArgument ml_lidar_scan (ml_lidar (), ml_grid_map (false (4), 1), [1 1])
%!error <^pose:> ml_lidar_scan (ml_lidar (), ml_grid_map (false (4), 1), [1 1])
%!error <ml_lidar_scan: not enough input arguments> ml_lidar_scan ()
