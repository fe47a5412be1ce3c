classdef MlPotentialField < MlObject
% MLPOTENTIALFIELD  A point-obstacle potential field that lives between calls.
%   f = MlPotentialField(goal, obstacles, 'zeta', 1, 'd', 20, 'eta', 2e4, 'rho0', 15)
%                                       as ml_potential_field
%   f = MlPotentialField(s)             s: a struct of ml_potential_field
%
%   Built and validated once; ml_field_potential, ml_field_force,
%   ml_field_grid, ml_plan_gradient, ml_plan_arm_trajectory, ml_plot_field
%   and ml_plot_quiver take it wherever they take the struct, with the
%   struct's results. Methods:
%     U = f.potential(P, ...)      ml_field_potential(f, P, ...)
%     F = f.force(P, ...)          ml_field_force(f, P, ...)
%     [U, Fx, Fy] = f.grid(xs, ys) ml_field_grid(f, xs, ys)
%     p = f.plan(start, ...)       ml_plan_gradient(f, start, ...)
%     s = f.to_struct()
%   Properties (read-only): goal, obstacles, zeta, d, eta, rho0.
%   Freed by delete(f) or clear f (see MlObject).
%
%   Example:
%     f = MlPotentialField([100 100], [30 10; 30 50; 50 10], 'eta', 2e5, 'rho0', 80);
%     p = f.plan([0 0]);  q = f.plan([0 20]);
%     {p.status, q.status}
  properties (SetAccess = private)
    goal = [];
    obstacles = [];
    zeta = 0;
    d = 0;
    eta = 0;
    rho0 = 0;
  end
  methods
    function obj = MlPotentialField(goal, varargin)
      if nargin < 1
        error ('Octave:invalid-fun-call', 'MlPotentialField: not enough input arguments (0 given, 1 needed); usage: f = MlPotentialField(goal, obstacles, ...) or MlPotentialField(s)');
      end
      if nargin == 1
        s = goal;  % a struct: checked by the MEX, which names it 'f'
      else
        s = ml_potential_field(goal, varargin{:});
      end
      obj.handle_ = motionlab_mex('field_object', s);
      obj.goal = s.goal; obj.obstacles = s.obstacles; obj.zeta = s.zeta;
      obj.d = s.d; obj.eta = s.eta; obj.rho0 = s.rho0;
    end
    function U = potential(obj, P, varargin)
      U = ml_field_potential(obj, P, varargin{:});
    end
    function F = force(obj, P, varargin)
      F = ml_field_force(obj, P, varargin{:});
    end
    function [U, Fx, Fy] = grid(obj, xs, ys)
      [U, Fx, Fy] = ml_field_grid(obj, xs, ys);
    end
    function p = plan(obj, start, varargin)
      p = ml_plan_gradient(obj, start, varargin{:});
    end
    function s = to_struct(obj)
      s = motionlab_mex('object_struct', obj);
    end
  end
end

%!test
%! % the object gives the struct's results
%! s = ml_potential_field([100 100], [30 10; 30 50; 50 10], 'eta', 2e5, 'rho0', 80);
%! f = MlPotentialField(s);
%! P = [3 4; 20 20; 60 40];
%! assert (f.potential(P), ml_field_potential(s, P));
%! assert (f.force(P), ml_field_force(s, P));
%! assert (f.plan([0 0]), ml_plan_gradient(s, [0 0]));
%! assert (ml_plan_gradient(f, [0 20], 'escape', true, 'seed', 3), ml_plan_gradient(s, [0 20], 'escape', true, 'seed', 3));
%! assert (f.to_struct(), s);
%! assert (f.rho0, 80);
%!test
%! % the attractive part alone is zeta/2 |p - goal|^2 inside d (a hand computation)
%! f = MlPotentialField([0 0], zeros(0, 2), 'zeta', 2, 'd', 20);
%! assert (f.potential([3 4], 'part', 'attractive'), 25, 1e-12);
%!error id=motionlab:invalidArgument MlPotentialField ([100 100], [30 10], 'rho0', -1)
%!error <^rho0:> MlPotentialField ([100 100], [30 10], 'rho0', -1)
%!error <^f:> MlPotentialField (5)
%!error <MlPotentialField: not enough input arguments> MlPotentialField ()
