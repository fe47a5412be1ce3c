function msg = hostile_check(fn, ids, fragment)
% HOSTILE_CHECK  Run one hostile call; return '' when it failed as it should.
%   msg = hostile_check(fn, ids, fragment)
%   ids: one identifier or a cell of accepted identifiers; fragment: one
%   text, or a cell with one per identifier. A non-empty fragment must start
%   the message (the argument's name, as in Python's ValueError); '~text'
%   means the message must contain text. A call that returns normally is a failure: a
%   hostile input must never give a result.
  if ischar(ids), ids = {ids}; end
  if ~iscell(fragment), fragment = repmat({fragment}, size(ids)); end
  try
    fn();
  catch err
    k = find(strcmp(err.identifier, ids), 1);
    if isempty(k)
      msg = sprintf('identifier %s (wanted %s): %s', err.identifier, strjoin(ids, '|'), err.message);
      return;
    end
    f = fragment{k};
    msg = '';
    if isempty(f)
      return;
    elseif f(1) == '~'   % '~text': the message must contain text
      if isempty(strfind(err.message, f(2:end)))
        msg = sprintf('message "%s" does not mention "%s"', err.message, f(2:end));
      end
    elseif ~strncmp(err.message, f, numel(f))
      msg = sprintf('message "%s" does not start with "%s"', err.message, f);
    end
    return;
  end
  msg = 'no error raised';
end
