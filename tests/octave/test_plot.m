% Octave tests of the two ways to make a figure: Octave's own plotting
% (gnuplot toolkit, invisible figure, print -dpngcairo: what tools/setup.sh
% installs) and the ml_plot_* functions, which draw with motionlab's
% renderer and need no toolkit. Every PNG is read back: its header must
% hold the requested size and its pixels must not be one colour.
id = 'motionlab:invalidArgument';
d = tempname(); mkdir(d);

function [w, h] = png_size(file)
  % width and height from the IHDR chunk (bytes 17..24, big-endian)
  fid = fopen(file, 'r');
  b = fread(fid, 24, 'uint8')';
  fclose(fid);
  assert(isequal(b(1:8), [137 80 78 71 13 10 26 10]), '%s: not a PNG', file);
  w = b(17:20) * (256 .^ (3:-1:0))';
  h = b(21:24) * (256 .^ (3:-1:0))';
end

function n = colours(img)
  n = size(unique(reshape(double(img), [], 3), 'rows'), 1);
end

have_imread = ~isempty(which('imread'));
function img = read_back(file, have_imread)
  % imread when Octave has an image reader, else the renderer's own image
  img = [];
  if have_imread
    try
      img = imread(file);
    catch
      img = [];
    end
  end
end

% ---- Octave's own toolkit -----------------------------------------------
tk = available_graphics_toolkits();
if any(strcmp(tk, 'gnuplot'))
  % gnuplot is "discouraged" and print misses ghostscript for other
  % formats: both warnings are expected here
  saved = warning('off', 'all');
  graphics_toolkit('gnuplot');
  f = figure('visible', 'off');
  xs = linspace(-10, 110, 41);
  fld = ml_potential_field([100 100], [30 10; 30 50; 50 10]);
  U = ml_field_grid(fld, xs, xs);
  contour(xs, xs, min(U, 3000), 20);
  hold on; plot([0 100], [0 100], 'r-'); hold off;
  own = fullfile(d, 'octave_own.png');
  print(f, own, '-dpngcairo', '-r50');
  close(f);
  warning(saved);
  assert(exist(own, 'file') == 2);
  [w, h] = png_size(own);
  assert(w > 50 && h > 50);
  img = read_back(own, have_imread);
  if ~isempty(img)
    assert(isequal(size(img)(1:2), [h w]));
    assert(colours(img) > 2);
  end
  printf('octave print -dpngcairo: %d x %d\n', w, h);
else
  printf('gnuplot toolkit not available: skipping Octave''s own print (toolkits: %s)\n', strjoin(tk, ', '));
end

% ---- ml_plot_*: one PNG each, with the size asked for ------------------
fld = ml_potential_field([100 100], [30 10; 30 50; 50 10], 'eta', 2e5, 'rho0', 80);
p = ml_plan_gradient(fld, [0 0]);
assert(strcmp(p.status, 'reached'));
occ = false(30, 40); occ(8:22, 18:21) = true;
m = ml_grid_map(occ, 0.1);
r = ml_astar(m, [0.45 1.45], [3.55 1.45], 'inflate', 0.1);
assert(strcmp(r.status, 'reached'));
arm = ml_planar_arm([60 60], [100 0], 0);
ik = ml_ik_jacobian(arm, [150 60], [0.5 0.5]);

calls = {
 'field', @(file) ml_plot_field(fld, file, 'start', [0 0], 'path', p, 'size', [400 300])
 'quiver', @(file) ml_plot_quiver(fld, file, 'start', [0 0], 'size', [400 300])
 'path_field', @(file) ml_plot_path(p, file, 'field', fld, 'size', [400 300])
 'path_map', @(file) ml_plot_path(r, file, 'map', m, 'size', [400 300])
 'map', @(file) ml_plot_map(m, file, 'path', r, 'inflate', 0.1, 'size', [400 300])
 'arm', @(file) ml_plot_arm(arm, [0.5 0.5; ik.q(:)'], file, 'target', [150 60], 'size', [400 300])
};
for k = 1:size(calls, 1)
  file = fullfile(d, ['ml_plot_' calls{k, 1} '.png']);
  out = calls{k, 2}(file);
  assert(strcmp(out, file), '%s: returned %s', calls{k, 1}, out);
  [w, h] = png_size(file);
  assert(w == 400 && h == 300, '%s: %d x %d', calls{k, 1}, w, h);
  img = read_back(file, have_imread);
  if isempty(img)
    img = calls{k, 2}('');   % the same figure as an array
  end
  assert(isequal(size(img), [300 400 3]) && isa(img, 'uint8'), '%s: image size', calls{k, 1});
  nc = colours(img);
  assert(nc > 10, '%s: only %d colours', calls{k, 1}, nc);
  % a white background with something drawn on it: white is the commonest
  % colour but far from all pixels
  white = mean(all(img == 255, 3)(:));
  assert(white > 0.2 && white < 0.97, '%s: %.2f of the pixels white', calls{k, 1}, white);
  printf('%-10s %d x %d, %d colours, %.0f %% white\n', calls{k, 1}, w, h, nc, 100 * white);
end

% The image form is the pixels the PNG holds.
img = ml_plot_map(m, 'size', [200 150]);
file = fullfile(d, 'same.png');
ml_plot_map(m, file, 'size', [200 150]);
back = read_back(file, have_imread);
if ~isempty(back)
  assert(isequal(back, img));
end

% SVG when the name ends in .svg; dpi scales a PNG.
svg = fullfile(d, 'field.svg');
ml_plot_field(fld, svg, 'title', 'vector');
s = fileread(svg);
assert(~isempty(strfind(s, '<svg')) && ~isempty(strfind(s, 'vector')));
ml_plot_path(p, fullfile(d, 'big.png'), 'size', [200 100], 'dpi', 300);
[w, h] = png_size(fullfile(d, 'big.png'));
assert(w == 600 && h == 300);

% Bad input names the argument.
ml_assert_error(@() ml_plot_field(fld, fullfile(d, 'x.jpg')), id, 'file');
ml_assert_error(@() ml_plot_map(m, 'inflate', -1), id, 'inflate');
ml_assert_error(@() ml_plot_arm(arm, [0 0 0]), id, 'Q');
ml_assert_error(@() ml_plot_path(p, fullfile(d, 'no', 'dir', 'x.png')), id, 'file');
ml_assert_error(@() ml_plot_quiver(fld, 'title'), id, 'options');

confirm_recursive_rmdir(false, 'local');
rmdir(d, 's');
