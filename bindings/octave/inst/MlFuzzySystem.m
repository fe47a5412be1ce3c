classdef MlFuzzySystem < MlObject
% MLFUZZYSYSTEM  A Mamdani fuzzy system that lives between calls.
%   fs = MlFuzzySystem(fll_text)                 as ml_fuzzy_system(fll_text)
%   fs = MlFuzzySystem(inputs, outputs, rules, ...)   as ml_fuzzy_system
%   fs = MlFuzzySystem(s)                        s: a struct of ml_fuzzy_system,
%                                                ml_fuzzy_from_fll or ml_fuzzy_correction_unit
%
%   The system is parsed once and kept; a struct is parsed from its FLL
%   text on every call. ml_fuzzy_evaluate, ml_fuzzy_membership and
%   ml_fuzzy_to_fll take it wherever they take the struct, with the
%   struct's results. Methods:
%     [Y, fired, activations] = fs.evaluate(X, ...)   ml_fuzzy_evaluate(fs, X, ...)
%     mu = fs.membership(variable, term, x)          ml_fuzzy_membership(fs, ...)
%     t = fs.to_fll(), s = fs.to_struct()
%   Properties (read-only): name, inputs, outputs, rules, defuzzifier.
%   Freed by delete(fs) or clear fs (see MlObject).
%
%   Example:
%     fs = MlFuzzySystem(ml_fuzzy_correction_unit());
%     Y = fs.evaluate([1 0.8 0.5; 0 0.5 0.5])   % [0.85; 0]
  properties (SetAccess = private)
    name = '';
    inputs = {};
    outputs = {};
    rules = {};
    defuzzifier = '';
  end
  methods
    function obj = MlFuzzySystem(varargin)
      if nargin < 1
        error ('Octave:invalid-fun-call', 'MlFuzzySystem: not enough input arguments (0 given, 1 needed); usage: fs = MlFuzzySystem(fll_text) or MlFuzzySystem(inputs, outputs, rules) or MlFuzzySystem(s)');
      end
      if nargin == 1 && isstruct (varargin{1})
        s = varargin{1};
        obj.handle_ = motionlab_mex('fuzzy_object', s);
        s = motionlab_mex('object_struct', obj);
      else
        s = ml_fuzzy_system(varargin{:});
        obj.handle_ = motionlab_mex('fuzzy_object', s);
      end
      obj.name = s.name; obj.inputs = s.inputs; obj.outputs = s.outputs;
      obj.rules = s.rules; obj.defuzzifier = s.defuzzifier;
    end
    function [Y, fired, activations] = evaluate(obj, X, varargin)
      [Y, fired, activations] = ml_fuzzy_evaluate(obj, X, varargin{:});
    end
    function mu = membership(obj, variable, term, x)
      mu = ml_fuzzy_membership(obj, variable, term, x);
    end
    function t = to_fll(obj)
      t = ml_fuzzy_to_fll(obj);
    end
    function s = to_struct(obj)
      s = motionlab_mex('object_struct', obj);
    end
  end
end

%!test
%! % the object gives the struct's results
%! s = ml_fuzzy_correction_unit();
%! fs = MlFuzzySystem(s);
%! X = [1 0.8 0.5; 0 0.5 0.5; -1 0.3 0.9];
%! [Y, F, A] = fs.evaluate(X);
%! [Y2, F2, A2] = ml_fuzzy_evaluate(s, X);
%! assert ({Y, F, A}, {Y2, F2, A2});
%! assert (Y(1:2), [0.85; 0], 1e-12);
%! assert (fs.membership('apf', 'med', [0.2 0.5]), ml_fuzzy_membership(s, 'apf', 'med', [0.2 0.5]));
%! assert (fs.to_fll(), s.fll);
%! assert (fs.to_struct(), s);
%! assert (fs.inputs, s.inputs);
%!test
%! % two systems alive at once each keep their own rules (no shared cache)
%! fin = struct('name', 'x', 'range', [0 10], 'terms', {{'lo', 'left_shoulder', [0 10]; 'hi', 'right_shoulder', [0 10]}});
%! fout = struct('name', 'y', 'range', [0 10], 'terms', {{'a', 'triangle', [0 1 2]; 'b', 'triangle', [8 9 10]}});
%! up = MlFuzzySystem(fin, fout, sprintf('if x is lo then y is a\nif x is hi then y is b'));
%! down = MlFuzzySystem(fin, fout, sprintf('if x is lo then y is b\nif x is hi then y is a'));
%! assert (up.evaluate(0), 1, 1e-12);     % x = 0 fires only 'lo': the centre of a
%! assert (down.evaluate(0), 9, 1e-12);
%! assert (up.evaluate(0), 1, 1e-12);
%!error id=motionlab:invalidArgument MlFuzzySystem ('hello world')
%!error <^fll:> MlFuzzySystem ('hello world')
%!error <^fs:> MlFuzzySystem (struct ('a', 1))
%!error <MlFuzzySystem: not enough input arguments> MlFuzzySystem ()
