% Octave counts from 1: indices in error messages, cells and indices in
% results and cells given as input (docs/octave.md, "Indices count from 1"),
% and a wrapper called with too few arguments says so, naming itself.
inv = 'motionlab:invalidArgument';

% ---- messages: the core's 0-based element names, shifted by the gateway
function msg = message_of(fn)
  msg = '';
  try
    fn();
  catch err
    msg = err.message;
    assert(strcmp(err.identifier, 'motionlab:invalidArgument'), err.identifier);
  end
  assert(~isempty(msg), 'no error raised');
end
% The second link is lengths(2), exactly as the user indexes the vector.
L = [1 0 2];
msg = message_of(@() ml_planar_arm(L));
assert(strcmp(msg, 'lengths: every link length must be positive (lengths(2) = 0)'), msg);
assert(L(2) == 0);
% name[i, j] -> name(i+1, j+1): the zero diagonal entry is M(2, 2).
M = [2 1; 1 0];
msg = message_of(@() ml_lcp_pgs(M, [1; 1]));
assert(~isempty(strfind(msg, '(M(2, 2) = 0)')), msg);
assert(M(2, 2) == 0);
% index words: the goal lies on the second segment (row 2 of the matrix).
S = [0 0 1 0; 2 2 3 3];
msg = message_of(@() ml_line_obstacle_field(S, [2.5 2.5]));
assert(strcmp(msg, 'goal: lies on obstacle segment 2'), msg);
% the third row of the input is the one with the NaN
X = [0 0.5 0.5; 1 0.5 0.5; 0 NaN 0.5];
msg = message_of(@() ml_fuzzy_evaluate(ml_fuzzy_correction_unit(), X));
assert(~isempty(strfind(msg, '(row 3 is nan)')), msg);
% values next to indices are not shifted: the radius -1 stays -1
msg = message_of(@() ml_point_robot({}, [0 0 1; 5 5 -1]));
assert(strcmp(msg, 'circles: radius of circle 2 must be positive (got -1)'), msg);
% quoted text is the user's own and stays as typed
msg = message_of(@() ml_astar(ml_grid_map(false(3), 1), [0.5 0.5], [2.5 2.5], 'variant', 'v[1]'));
assert(~isempty(strfind(msg, '''v[1]''')), msg);

% an error of the user's own cost function is Octave's text: never shifted
try
  ml_emcoa(@(X) error('my:id', 'x[1] and row 0 of mine'), [0 0], [1 1], 'max_iterations', 1);
  error('no error');
catch err
  assert(strcmp(err.identifier, 'motionlab:runtimeError'), err.identifier);
  assert(~isempty(strfind(err.message, 'x[1] and row 0 of mine')), err.message);
end

% ---- cells: A* and the map's own conversions agree, 1-based
occ = false(50, 60);
occ(31, 41) = true;             % the cell of the world point (40.5, 30.5)
m = ml_grid_map(occ, 1);
goal = [40.5 30.5];
gc = ml_map_to_cell(m, goal);
assert(isequal(gc, [31 41]));
assert(m.occupied(gc(1), gc(2)));
msg = message_of(@() ml_astar(m, [0.5 0.5], goal));
assert(~isempty(strfind(msg, sprintf('cell (%d, %d)', gc(1), gc(2)))), msg);
% A start cell given 1-based round-trips: cell -> world -> A* -> cell.
start_cell = [3 5];
start = ml_map_to_world(m, start_cell);
assert(isequal(start, [4.5 2.5]));     % column 5 spans x in [4, 5), row 3 spans y in [2, 3)
assert(isequal(ml_map_to_cell(m, start), start_cell));
g2 = [20.5 10.5];
r = ml_astar(m, start, g2);
assert(strcmp(r.status, 'reached'));
assert(isequal(r.cells(1, :), start_cell));
assert(isequal(r.cells(end, :), ml_map_to_cell(m, g2)));
assert(isequal(r.cells, ml_map_to_cell(m, r.path)));
assert(isequal(ml_map_to_world(m, r.cells), r.path));
assert(~any(occ(sub2ind(size(occ), r.cells(:, 1), r.cells(:, 2)))));

% ---- index results of the planners are rows of their own outputs
ex = ml_p004_example(1);
t = ml_level_expansion(ex.robot, ex.start, ex.goal, 'dt', ex.duration, 'max_levels', 1, 'Kp', ex.Kp, 'Kd', ex.Kd);
assert(t.parents(1) == 0 && t.input_index(1) == 0);        % the root
assert(t.parents(t.goal_node) == 1);                        % a child of row 1
assert(t.input_index(t.goal_node) == 1);                    % the first input, PD
assert(isequal(t.nodes(t.path_nodes(end), :), t.nodes(t.goal_node, :)));

% ---- too few arguments: the wrapper names itself and its usage line
inst = fileparts(which('ml_arm_fk'));
files = dir(fullfile(inst, 'ml_*.m'));
checked = 0;
for i = 1:numel(files)
  name = files(i).name(1:end - 2);
  text = fileread(fullfile(inst, files(i).name));
  tok = regexp(text, 'if nargin < (\d+)  % else a missing', 'tokens', 'once');
  if isempty(tok), continue; end
  try
    feval(name);
    error('%s () raised no error', name);
  catch err
    assert(strcmp(err.identifier, 'Octave:invalid-fun-call'), [name ': ' err.identifier]);
    want = sprintf('%s: not enough input arguments (0 given, %s needed); usage: ', name, tok{1});
    assert(strncmp(err.message, want, numel(want)), err.message);
    usage = err.message(numel(want) + 1:end);
    % the usage shown is one of the help's own usage lines
    assert(~isempty(strfind(get_help_text(name), ['   ' usage])), [name ': ' usage]);
  end
  checked = checked + 1;
end
assert(checked >= 74, sprintf('only %d wrappers check nargin', checked));
% one argument short of the form in the usage line
try
  ml_astar(m, start);
  error('no error');
catch err
  assert(strcmp(err.message, ['ml_astar: not enough input arguments (2 given, 3 needed); ' ...
                              'usage: r = ml_astar(m, start, goal)']), err.message);
end
