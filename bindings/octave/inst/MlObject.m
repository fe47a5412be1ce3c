classdef MlObject < handle
% MLOBJECT  Base of motionlab's handle classes: a native object that lives between calls.
%   MlGridMap, MlFuzzySystem, MlPotentialField, MlLineObstacleField and the
%   optimisers MlCOA, MlMCOA, MlEMCOA, MlGA derive from it. Each holds the
%   handle of a core object in the MEX's registry: it is made once by the
%   constructor, and freed by delete(obj) or when the last variable holding
%   it is cleared. A second delete does nothing. Using a deleted object, or
%   one kept across `clear functions` / `clear motionlab_mex` (which unload
%   the MEX and free every native object with it; `clear all` does too, and
%   clears the variables), is an error with the identifier
%   motionlab:invalidArgument naming the argument; make the object again.
%   (Octave 7's `clear mex` leaves motionlab's MEX loaded.)
%   motionlab_mex('objects') counts the live native objects.
%
%   Example:
%     n = motionlab_mex('objects');
%     m = MlGridMap(false(3), 1);
%     motionlab_mex('objects') - n    % 1
%     delete(m);
%     motionlab_mex('objects') - n    % 0
  properties (SetAccess = protected, Hidden = true)
    handle_ = [];  % [session id] in the MEX's registry
  end
  methods
    function obj = MlObject()
      % A subclass's constructor sets handle_.
    end
    function delete(obj)
      % Frees the native object; nothing when it is freed already (a second
      % delete, or the MEX unloaded since). handle_ is left as it is: ids
      % are never reused, and after `clear functions` Octave refuses to set
      % a protected property from a delete method.
      if ~isempty (obj.handle_)
        motionlab_mex('object_release', obj.handle_);
      end
    end
  end
end

%!test
%! n = motionlab_mex('objects');
%! m = MlGridMap(false(3), 1);
%! assert (motionlab_mex('objects'), n + 1);
%! delete (m);
%! assert (motionlab_mex('objects'), n);
%! delete (m);   % a second delete does nothing
%! assert (motionlab_mex('objects'), n);
%!test
%! % clearing the last variable frees the native object
%! n = motionlab_mex('objects');
%! f = MlPotentialField([100 100], [30 10]);
%! g = f;  clear f;
%! assert (motionlab_mex('objects'), n + 1);
%! clear g;
%! assert (motionlab_mex('objects'), n);
%!error <^m: the object was deleted> m = MlGridMap (false (3), 1); delete (m); ml_map_clearance (m)
