classdef MlObject < handle
% MLOBJECT  Base of motionlab's handle classes: a native object that lives between calls.
%   MlGridMap, MlFuzzySystem, MlPotentialField, MlLineObstacleField and the
%   optimisers MlCOA, MlMCOA, MlEMCOA, MlGA derive from it. Each holds the
%   handle of a core object in the MEX's registry: it is made once by the
%   constructor, and freed by delete(obj) or when the last variable holding
%   it is cleared. A second delete does nothing. Using a deleted object, or
%   one kept across `clear mex` / `clear all` (which free the registry with
%   the MEX), is an error with the identifier motionlab:invalidArgument
%   naming the argument; make the object again.
%   motionlab_mex('objects') counts the live native objects.
%
%   Example:
%     n = motionlab_mex('objects');
%     m = MlGridMap(false(3), 1);
%     motionlab_mex('objects') - n    % 1
%     delete(m);
%     motionlab_mex('objects') - n    % 0
  properties (SetAccess = protected, Hidden = true)
    handle_ = [];  % [session id] in the MEX's registry; [] once deleted
  end
  methods
    function delete(obj)
      % Frees the native object; nothing when it is freed already (a second
      % delete, or the MEX unloaded since by clear mex).
      if ~isempty (obj.handle_)
        motionlab_mex('object_release', obj.handle_);
        obj.handle_ = [];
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
%!error <^m: the MlGridMap was deleted> m = MlGridMap (false (3), 1); delete (m); ml_map_clearance (m)
