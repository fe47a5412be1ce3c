function ml_assert_error(fn, identifier, fragment)
% ML_ASSERT_ERROR  Check that calling FN raises an error with IDENTIFIER.
%   ml_assert_error(@() ml_fk([1 1], [NaN 0]), 'motionlab:invalidArgument', 'q')
%   The optional FRAGMENT must appear in the error message (e.g. the argument name);
%   for motionlab:invalidArgument the message must start with it, as in Python.
  raised = false;
  try
    fn();
  catch err
    raised = true;
    if ~strcmp(err.identifier, identifier)
      error('ml_assert_error: expected identifier %s, got %s (%s)', identifier, err.identifier, err.message);
    end
    if nargin > 2 && isempty(strfind(err.message, fragment))
      error('ml_assert_error: message "%s" does not mention "%s"', err.message, fragment);
    end
    % invalid arguments carry the core's message unchanged: it starts with the argument's name
    if nargin > 2 && strcmp(identifier, 'motionlab:invalidArgument') && ~strncmp(err.message, fragment, numel(fragment))
      error('ml_assert_error: message "%s" does not start with "%s"', err.message, fragment);
    end
  end
  if ~raised
    error('ml_assert_error: no error raised (expected %s)', identifier);
  end
end
