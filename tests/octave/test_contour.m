function test_contour()
% ml_contour_lines against the closed form of a paraboloid's level sets.
  id = 'motionlab:invalidArgument';
  xs = linspace(-2, 2, 81); ys = linspace(-2, 2, 61);
  [X, Y] = meshgrid(xs, ys);
  C = ml_contour_lines(xs, ys, X.^2 + Y.^2, 1);
  assert(iscell(C) && numel(C) == 1);
  P = C{1};
  assert(size(P, 2) == 2 && rows(P) > 50);
  assert(norm(P(1, :) - P(end, :)) < 1e-12);            % closed
  % linear interpolation of r^2 between samples: error below h^2/(8r)
  h = max(xs(2) - xs(1), ys(2) - ys(1));
  assert(max(abs(hypot(P(:, 1), P(:, 2)) - 1)) < h^2 / 4);
  assert(isempty(ml_contour_lines(xs, ys, X.^2 + Y.^2, 100)));   % above the range
  Z = X; Z(1:5, :) = NaN;
  L = ml_contour_lines(xs, ys, Z, 0.5);                 % a line x = 0.5, NaN rows skipped
  assert(numel(L) == 1 && max(abs(L{1}(:, 1) - 0.5)) < 1e-12);
  assert(min(L{1}(:, 2)) >= ys(5) - 1e-12);
  ml_assert_error(@() ml_contour_lines(xs, ys, X.^2, NaN), id, 'level');
  ml_assert_error(@() ml_contour_lines(xs, ys, zeros(3, 3), 0), id, 'Z');
  ml_assert_error(@() ml_contour_lines([0 NaN 1], [0 1], zeros(2, 3), 0), id, 'xs');
end
