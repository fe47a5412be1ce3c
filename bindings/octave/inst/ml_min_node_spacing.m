function ts = ml_min_node_spacing(p0, v0, p1, p2, v2, v_max)
% ML_MIN_NODE_SPACING  Smallest node spacing keeping |q'(t)| <= v_max.
%   ts = ml_min_node_spacing(p0, v0, p1, p2, v2, v_max)
%   For the two cubics of ml_two_cubic, the maximum is taken over the whole
%   curve, not only the nodes. Closed form for zero end velocities; a
%   bracketed search otherwise. Errors (motionlab:invalidArgument) when
%   |v0| or |v2| exceeds v_max.
%
%   Example:
%     ts = ml_min_node_spacing(0, 0, 0.5, 1.2, 0, 1.0)   % 0.96
  ts = motionlab_mex('min_node_spacing', p0, v0, p1, p2, v2, v_max);
end
