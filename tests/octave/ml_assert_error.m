function ml_assert_error(fn, identifier, fragment)
% ML_ASSERT_ERROR  Check that calling FN raises an error with IDENTIFIER.
%   ml_assert_error(@() ml_fk([1 1], [NaN 0]), 'motionlab:invalidArgument', 'q')
%   The optional FRAGMENT must appear in the error message (e.g. the argument name).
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
  end
  if ~raised
    error('ml_assert_error: no error raised (expected %s)', identifier);
  end
end
