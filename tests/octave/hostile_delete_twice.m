function hostile_delete_twice(obj)
% HOSTILE_DELETE_TWICE  Frees OBJ's native object through the MEX twice; the second must fail.
  h = obj.handle_;
  motionlab_mex('object_delete', h);
  motionlab_mex('object_delete', h);
end
