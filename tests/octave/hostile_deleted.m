function obj = hostile_deleted(obj)
% HOSTILE_DELETED  The handle object OBJ after delete(obj): its native object is freed.
  delete(obj);
end
