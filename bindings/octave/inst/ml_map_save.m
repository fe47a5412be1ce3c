function ml_map_save(m, yaml_path)
% ML_MAP_SAVE  Write a map as map_server YAML plus a PGM beside it.
%   ml_map_save(m, yaml_path)
%
%   The PGM gets the YAML's stem (map.yaml -> map.pgm); free cells are 254,
%   occupied 0, unknown 205, with the default thresholds and negate 0.
%
%   Example:
%     m = ml_grid_map(eye(3) > 0, 0.1);
%     ml_map_save(m, [tempdir '/eye.yaml']);
  if nargin < 2  % else a missing argument is 'undefined', or calls a function of its name
    error ('Octave:invalid-fun-call', 'ml_map_save: not enough input arguments (%d given, 2 needed); usage: ml_map_save(m, yaml_path)', nargin);
  end
  motionlab_mex('map_save', m, yaml_path);
end

%!test
%! % free cells are written 254 and occupied 0, top row first; loading gives the map back
%! d = tempname(); mkdir(d);
%! occ = logical([1 0 0; 0 0 1]);
%! ml_map_save(ml_grid_map(occ, 0.1, [2 3]), fullfile(d, 'm.yaml'));
%! fid = fopen(fullfile(d, 'm.pgm'), 'r'); bytes = fread(fid, Inf, 'uint8=>double')'; fclose(fid);
%! m = ml_grid_map_load(fullfile(d, 'm.yaml'));
%! confirm_recursive_rmdir(false, 'local'); rmdir(d, 's');
%! assert (char (bytes(1:2)), 'P5');
%! assert (bytes(end-5:end), [254 254 0 0 254 254]);
%! assert (m.occupied, occ);
%! assert ([m.resolution m.origin], [0.1 2 3], 1e-12);
%!error id=motionlab:invalidArgument ml_map_save (ml_grid_map (false (2), 1), fullfile (tempname (), 'missing_dir', 'm.yaml'))
%!error <^path:> ml_map_save (ml_grid_map (false (2), 1), fullfile (tempname (), 'missing_dir', 'm.yaml'))
%!error <ml_map_save: not enough input arguments> ml_map_save ()
