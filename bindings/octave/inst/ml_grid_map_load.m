function m = ml_grid_map_load(yaml_path)
% ML_GRID_MAP_LOAD  Load a ROS map_server map (YAML + PGM).
%   m = ml_grid_map_load(yaml_path)
%
%   Reads the YAML keys image, resolution, origin ([x y yaw], yaw must be 0),
%   occupied_thresh, free_thresh, negate, mode and the PGM (P5 or P2) it
%   names. Returns the map struct of ml_grid_map; unknown cells are marked
%   in m.unknown and count as occupied in m.occupied. Bad files raise
%   motionlab:invalidArgument naming 'path' or the YAML key.
%
%   Example:
%     m = ml_grid_map_load('data/p003/u_shape.yaml');
%     ml_plot_map(m, 'map.png', 'inflate', 0.2);
  if nargin < 1  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_grid_map_load: not enough input arguments (%d given, 1 needed); usage: m = ml_grid_map_load(yaml_path)', nargin);
  end
  m = motionlab_mex('grid_map_load', yaml_path);
end

%!test
%! % a 3 x 2 ASCII PGM: black (0) is occupied, 254 free; its top row is the highest y
%! d = tempname(); mkdir(d);
%! fid = fopen(fullfile(d, 'tiny.pgm'), 'w'); fprintf(fid, 'P2\n3 2\n255\n0 254 254\n254 254 0\n'); fclose(fid);
%! fid = fopen(fullfile(d, 'tiny.yaml'), 'w');
%! fprintf(fid, 'image: tiny.pgm\nresolution: 0.25\norigin: [1.0, -2.0, 0.0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: 0\n');
%! fclose(fid);
%! m = ml_grid_map_load(fullfile(d, 'tiny.yaml'));
%! confirm_recursive_rmdir(false, 'local'); rmdir(d, 's');
%! assert (m.occupied, logical ([0 0 1; 1 0 0]));
%! assert ([m.resolution m.origin], [0.25 1 -2]);
%!error id=motionlab:invalidArgument ml_grid_map_load (fullfile (tempdir (), 'no such map.yaml'))
%!error <^path:> ml_grid_map_load (fullfile (tempdir (), 'no such map.yaml'))
%!error <ml_grid_map_load: not enough input arguments> ml_grid_map_load ()
