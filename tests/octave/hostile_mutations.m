function cases = hostile_mutations(fn, args, spec, opts, nreq, takes_options)
% HOSTILE_MUTATIONS  Hostile variants of one good call, each with its expected error.
%   cases = hostile_mutations(fn, args, spec, opts, nreq, takes_options)
%   fn    the wrapper (function handle); args: a good positional argument list
%   spec  one 'kind:name' per positional argument ('' skips it); name is how
%         the error message must start. Kinds:
%           num   finite numbers, not empty      num0  finite, may be empty
%           nf    numbers, non-finite allowed    pos   finite and > 0
%           mat   as num, and its transpose has the wrong shape
%           struct  a struct made by a constructor (first field removed, not a struct, array)
%           struct0 as struct, and empty is allowed
%           str   a string           bool  a logical scalar
%           cost  function handle or test-function name
%   opts  {name, kind; ...} name/value options, kinds num | num0 ([] means the
%         default) | pos | int (whole
%         number) | posint (whole, > 0) | str (one of a set) | text (any
%         string) | bool | nf (numbers, non-finite allowed)
%   nreq  how many of args are required (fewer must fail)
%   Returns rows {label, thunk, ids, fragment}.
  inv = 'motionlab:invalidArgument';
  cases = {};
  for i = 1:numel(spec)
    if isempty(spec{i}), continue; end
    parts = strsplit(spec{i}, ':');
    kind = parts{1}; name = parts{2};
    good = args{i};
    bad = {};   % {label, value}
    switch kind
      case {'num', 'num0', 'pos', 'mat', 'nf'}
        if ~strcmp(kind, 'nf') && ~isempty(good)
          v = good; v(1) = NaN; bad(end + 1, :) = {'NaN', v};
          v = good; v(end) = Inf; bad(end + 1, :) = {'Inf', v};
          v = good; v(1) = -Inf; bad(end + 1, :) = {'-Inf', v};
        end
        if ~any(strcmp(kind, {'num0'}))
          bad(end + 1, :) = {'empty', []};
        end
        bad(end + 1, :) = {'char', 'abc'};
        bad(end + 1, :) = {'cell', {good}};
        bad(end + 1, :) = {'struct', struct('x', 1)};
        if ~isempty(good)   % an empty array of another class still means "none"
          bad(end + 1, :) = {'single', single(good)};
          bad(end + 1, :) = {'int32', int32(good)};
          bad(end + 1, :) = {'sparse', sparse(double(good))};
        end
        bad(end + 1, :) = {'function handle', @sin};
        if ~isempty(good)
          bad(end + 1, :) = {'logical', true(size(good))};
          bad(end + 1, :) = {'complex', good + 1i};
        end
        if strcmp(kind, 'pos')
          v = good; v(1) = -abs(v(1)) - 1; bad(end + 1, :) = {'negative', v};
          v = good; v(1) = 0; bad(end + 1, :) = {'zero', v};
        end
        if strcmp(kind, 'mat')
          bad(end + 1, :) = {'transposed', good.'};
          bad(end + 1, :) = {'3-D', cat(3, good, good)};
        end
      case {'struct', 'struct0'}
        % Only the first field: structs carry read-only extras (width,
        % height, ...) that are not read back; the fields that are read
        % have hand-written cases in test_hostile.
        f = fieldnames(good);
        bad(end + 1, :) = {['missing field ' f{1}], rmfield(good, f{1})};
        bad(end + 1, :) = {'double', 5};
        bad(end + 1, :) = {'char', 'abc'};
        bad(end + 1, :) = {'cell', {good}};
        if strcmp(kind, 'struct')
          bad(end + 1, :) = {'struct array', [good good]};
          bad(end + 1, :) = {'empty', []};
        end
      case 'str'
        bad(end + 1, :) = {'number', 5};
        bad(end + 1, :) = {'cell', {good}};
        bad(end + 1, :) = {'char matrix', ['ab'; 'cd']};
      case 'bool'
        bad(end + 1, :) = {'char', 'abc'};
        bad(end + 1, :) = {'two values', [true false]};
        bad(end + 1, :) = {'empty', []};
        bad(end + 1, :) = {'NaN', NaN};
      case 'cost'
        bad(end + 1, :) = {'number', 5};
        bad(end + 1, :) = {'unknown name', 'no_such_cost'};
        bad(end + 1, :) = {'cell', {good}};
      otherwise
        error('hostile_mutations: unknown kind %s', kind);
    end
    for k = 1:size(bad, 1)
      a = args; a{i} = bad{k, 2};
      cases(end + 1, :) = {sprintf('%s %s', name, bad{k, 1}), @() fn(a{:}), inv, name};
    end
  end

  for i = 1:size(opts, 1)
    name = opts{i, 1}; kind = opts{i, 2};
    bad = {'char', 'abc'; 'cell', {1}};
    if ~strcmp(kind, 'num0'), bad(end + 1, :) = {'empty', []}; end
    switch kind
      case {'num', 'num0', 'pos', 'int', 'posint'}
        bad(end + 1, :) = {'NaN', NaN};
        bad(end + 1, :) = {'Inf', Inf};
        bad(end + 1, :) = {'vector', [1 2 3]};
        if any(strcmp(kind, {'pos', 'posint'})), bad(end + 1, :) = {'negative', -1}; end
        if any(strcmp(kind, {'int', 'posint'})), bad(end + 1, :) = {'fraction', 2.5}; end
      case 'str'
        bad = {'number', 5; 'unknown value', 'no_such_value'; 'char matrix', ['ab'; 'cd']};
      case 'text'
        bad = {'number', 5; 'cell', {'a'}; 'char matrix', ['ab'; 'cd']};
      case 'bool'
        bad = {'char', 'abc'; 'two values', [true false]; 'NaN', NaN};
      case 'nf'
        % non-finite allowed: only the type is checked
      otherwise
        error('hostile_mutations: unknown option kind %s', kind);
    end
    for k = 1:size(bad, 1)
      a = [args, {name, bad{k, 2}}];
      cases(end + 1, :) = {sprintf('option %s %s', name, bad{k, 1}), @() fn(a{:}), inv, name};
    end
  end

  % Too few arguments: the wrapper's nargin check (Octave:invalid-fun-call)
  % names the wrapper itself, not an argument that is then 'undefined' or a
  % function that happens to share an argument's name (lower, path, ...).
  % A wrapper with several forms (ml_fuzzy_system) may leave a short form
  % to the gateway (motionlab:invalidArgument).
  few = {inv, 'Octave:invalid-fun-call'};
  fewmsg = {'', ['~' func2str(fn) ': not enough input arguments']};
  if nreq > 0
    cases(end + 1, :) = {'no arguments', @() fn(), few, fewmsg};
    a = args(1:nreq - 1);
    cases(end + 1, :) = {'one argument too few', @() fn(a{:}), few, fewmsg};
  end
  if takes_options
    a = [args, {'no_such_option', 1}];
    cases(end + 1, :) = {'unknown option', @() fn(a{:}), inv, 'no_such_option'};
    a = [args, {opt_name(opts)}];
    cases(end + 1, :) = {'option without value', @() fn(a{:}), inv, 'options'};
    a = [args, {5, 1}];
    cases(end + 1, :) = {'option name not a string', @() fn(a{:}), inv, 'option name'};
  else
    a = [args, {1, 2, 3, 4, 5, 6, 7}];
    cases(end + 1, :) = {'too many arguments', @() fn(a{:}), {inv, 'Octave:invalid-fun-call'}, {'', '~called with too many inputs'}};
  end
end

function n = opt_name(opts)
  if isempty(opts), n = 'tol'; else, n = opts{1, 1}; end
end
