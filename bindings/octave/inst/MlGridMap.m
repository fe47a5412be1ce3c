classdef MlGridMap < MlObject
% MLGRIDMAP  An occupancy grid map that lives between calls.
%   m = MlGridMap(occupied, resolution)          as ml_grid_map
%   m = MlGridMap(occupied, resolution, origin)
%   m = MlGridMap(path)                          a map_server YAML, as ml_grid_map_load
%   m = MlGridMap(s)                             s: a struct of ml_grid_map / ml_grid_map_load
%
%   The map is built and validated once. What planning derives from it is
%   computed on first use and kept: the clearance (distance transform) of
%   the costmap A* and of ml_map_clearance, and the map inflated by a robot
%   radius (the last four radii). Every function that takes a grid-map
%   struct also takes the object (ml_astar, ml_map_*, ml_via_point_cost,
%   ml_lidar_scan, ml_navigate, ml_plot_map, ml_plot_path 'map'); results
%   are those of the struct. The methods call those functions:
%     r = m.astar(start, goal, ...)      ml_astar(m, start, goal, ...)
%     D = m.clearance()                  ml_map_clearance(m)
%     m2 = m.inflate(radius)             a new MlGridMap of ml_map_inflate(m, radius)
%     C = m.to_cell(P), P = m.to_world(C), b = m.is_occupied(P),
%     b = m.polyline_collides(P), m.save(path), s = m.to_struct()
%     i = m.cache_info()                 has_clearance_cache, clearance_computations,
%                                        inflations, cached_inflations
%   Properties (read-only): width, height, resolution, origin.
%   delete(m) or clear m frees it; after `clear functions` an old object
%   is a clear error (motionlab:invalidArgument, "stale handle"): make it
%   again (see MlObject).
%
%   Example:
%     occ = false(40, 60); occ(10:30, 28:32) = true;
%     m = MlGridMap(occ, 0.1);
%     r1 = m.astar([0.5 2.0], [5.5 2.0], 'variant', 'costmap', 'inflate', 0.2);
%     r2 = m.astar([0.5 0.5], [5.5 3.5], 'variant', 'costmap', 'inflate', 0.2);
%     m.cache_info().clearance_computations   % 1: the second plan reused it
  properties (SetAccess = private)
    width = 0;
    height = 0;
    resolution = 0;
    origin = [0 0];
  end
  methods
    function obj = MlGridMap(a, resolution, origin)
      if nargin < 1
        error ('Octave:invalid-fun-call', 'MlGridMap: not enough input arguments (0 given, 1 needed); usage: m = MlGridMap(occupied, resolution) or MlGridMap(path) or MlGridMap(s)');
      end
      if nargin == 1 && ischar (a)
        s = ml_grid_map_load(a);
      elseif nargin == 1 && isa (a, 'MlGridMap')
        s = a.to_struct();
      elseif nargin == 1
        s = a;  % a struct: checked by the MEX, which names it 'm'
      elseif nargin == 2
        s = ml_grid_map(a, resolution);
      else
        s = ml_grid_map(a, resolution, origin);
      end
      obj.handle_ = motionlab_mex('map_object', s);
      obj.width = s.width; obj.height = s.height;
      obj.resolution = s.resolution; obj.origin = s.origin;
    end
    function r = astar(obj, varargin)
      r = ml_astar(obj, varargin{:});
    end
    function D = clearance(obj)
      D = ml_map_clearance(obj);
    end
    function m2 = inflate(obj, radius)
      m2 = MlGridMap(ml_map_inflate(obj, radius));
    end
    function C = to_cell(obj, P)
      C = ml_map_to_cell(obj, P);
    end
    function P = to_world(obj, C)
      P = ml_map_to_world(obj, C);
    end
    function b = is_occupied(obj, P)
      b = ml_map_is_occupied(obj, P);
    end
    function b = polyline_collides(obj, P)
      b = ml_map_polyline_collides(obj, P);
    end
    function save(obj, path)
      ml_map_save(obj, path);
    end
    function s = to_struct(obj)
      s = motionlab_mex('object_struct', obj);
    end
    function i = cache_info(obj)
      i = motionlab_mex('map_object_info', obj);
    end
  end
end

%!test
%! % the object plans as the struct does, and computes the clearance once
%! occ = false(20, 30); occ(5:15, 14:16) = true;
%! s = ml_grid_map(occ, 0.1);
%! m = MlGridMap(occ, 0.1);
%! assert ([m.width m.height m.resolution], [30 20 0.1]);
%! assert (m.cache_info().has_clearance_cache, false);
%! a = ml_astar(s, [0.25 1.05], [2.75 1.05], 'variant', 'costmap');
%! b = m.astar([0.25 1.05], [2.75 1.05], 'variant', 'costmap');
%! assert (b, a);
%! c = ml_astar(m, [0.25 0.25], [2.75 1.85], 'variant', 'costmap');
%! assert (c, ml_astar(s, [0.25 0.25], [2.75 1.85], 'variant', 'costmap'));
%! assert (m.cache_info().clearance_computations, 1);
%! assert (m.clearance(), ml_map_clearance(s));
%! assert (m.cache_info().clearance_computations, 1);
%! assert (m.to_struct(), s);
%!test
%! % an inflated copy is a map object of its own, equal to the struct's inflation
%! m = MlGridMap(logical([0 0 0; 0 1 0; 0 0 0]), 1);
%! assert (m.inflate(1).to_struct(), ml_map_inflate(m.to_struct(), 1));
%!error id=motionlab:invalidArgument MlGridMap (false (3), 0)
%!error <^resolution:> MlGridMap (false (3), 0)
%!error <^m:> MlGridMap (struct ('a', 1))
%!error <MlGridMap: not enough input arguments> MlGridMap ()
%!error <^m: the object was deleted> m = MlGridMap (false (3), 1); delete (m); m.clearance ()
