classdef MlLineObstacleField < MlObject
% MLLINEOBSTACLEFIELD  A line-obstacle potential field that lives between calls.
%   f = MlLineObstacleField(segments, goal, 's', 2, 'r', 0.3, 'beta', 2, 'm', 10)
%                                        as ml_line_obstacle_field
%   f = MlLineObstacleField(s)           s: a struct of ml_line_obstacle_field
%
%   Built and validated once; ml_lfield_potential, ml_lfield_grid,
%   ml_cspace_potential, ml_fitness_space and ml_plot_field take it
%   wherever they take the struct, with the struct's results. Methods:
%     [V, G, W] = f.potential(P, ...)   ml_lfield_potential(f, P, ...)
%     V = f.grid(xs, ys, ...)           ml_lfield_grid(f, xs, ys, ...)
%     s = f.to_struct()
%   Properties (read-only): segments, goal, s, r, beta, m.
%   Freed by delete(f) or clear f (see MlObject).
%
%   Example:
%     f = MlLineObstacleField([1.2 -1.0 1.2 -0.4], [1.7 0.5]);
%     V = f.grid(0:0.5:2, -1:0.5:1);
  properties (SetAccess = private)
    segments = [];
    goal = [];
    s = 0;
    r = 0;
    beta = 0;
    m = 0;
  end
  methods
    function obj = MlLineObstacleField(segments, varargin)
      if nargin < 1
        error ('Octave:invalid-fun-call', 'MlLineObstacleField: not enough input arguments (0 given, 1 needed); usage: f = MlLineObstacleField(segments, goal, ...) or MlLineObstacleField(s)');
      end
      if nargin == 1
        st = segments;  % a struct: checked by the MEX, which names it 'f'
      else
        st = ml_line_obstacle_field(segments, varargin{:});
      end
      obj.handle_ = motionlab_mex('lfield_object', st);
      obj.segments = st.segments; obj.goal = st.goal; obj.s = st.s;
      obj.r = st.r; obj.beta = st.beta; obj.m = st.m;
    end
    function [V, G, W] = potential(obj, P, varargin)
      [V, G, W] = ml_lfield_potential(obj, P, varargin{:});
    end
    function V = grid(obj, xs, ys, varargin)
      V = ml_lfield_grid(obj, xs, ys, varargin{:});
    end
    function st = to_struct(obj)
      st = motionlab_mex('object_struct', obj);
    end
  end
end

%!test
%! % the object gives the struct's results
%! st = ml_line_obstacle_field([1.2 -1.0 1.2 -0.4], [1.7 0.5]);
%! f = MlLineObstacleField([1.2 -1.0 1.2 -0.4], [1.7 0.5]);
%! P = [1 2; 0 0; 1 1];
%! [V, G, W] = f.potential(P);
%! [V2, G2, W2] = ml_lfield_potential(st, P);
%! assert ({V, G, W}, {V2, G2, W2});
%! assert (f.grid(0:0.5:2, -1:0.5:1), ml_lfield_grid(st, 0:0.5:2, -1:0.5:1));
%! assert (f.to_struct(), st);
%! arm = ml_planar_arm([1 1]);
%! assert (ml_cspace_potential(arm, f, 'resolution', 8), ml_cspace_potential(arm, st, 'resolution', 8));
%!error id=motionlab:invalidArgument MlLineObstacleField ([1.2 -1.0 1.2 -0.4], [1.7 0.5], 's', -1)
%!error <^s:> MlLineObstacleField ([1.2 -1.0 1.2 -0.4], [1.7 0.5], 's', -1)
%!error <^f:> MlLineObstacleField (5)
%!error <MlLineObstacleField: not enough input arguments> MlLineObstacleField ()
