function l = ml_lidar(varargin)
% ML_LIDAR  A simulated 2-D laser scanner (the paper's Hokuyo URG-04LX), as a struct.
%   l = ml_lidar()
%   l = ml_lidar('range_min', 0.02, 'range_max', 5.6, 'fov', fov, ...
%                'step', step, 'rate', 10, 'noise_sigma', 0, 'seed', 0)
%   (the defaults, with fov 240 degrees and step 360/1024 degrees; ranges
%   in docs/options.md)
%   Angles in radians, ranges in metres, rate in Hz. Returns a struct with
%   those fields and beams (683 for the defaults).
%
%   Example:
%     l = ml_lidar('noise_sigma', 0.01, 'seed', 3);
%     l.beams      % 683
%
%   See also ml_lidar_scan, ml_navigate.
  l = motionlab_mex('lidar', varargin{:});
end

%!test
%! % beams = floor(fov / step) + 1 = floor(240/360 * 1024) + 1
%! l = ml_lidar();
%! assert (l.beams, 683);
%! assert ([l.range_min l.range_max], [0.02 5.6]);
%! assert (ml_lidar ('fov', pi, 'step', pi/10).beams, 11);
%!error id=motionlab:invalidArgument ml_lidar ('range_min', 3, 'range_max', 2)
%!error <^range_max:> ml_lidar ('range_min', 3, 'range_max', 2)
%!error <^options:> ml_lidar ('range_min')
