function fs = ml_fuzzy_correction_unit()
% ML_FUZZY_CORRECTION_UNIT  The fuzzy correction unit of docs/models/p000.md
%   fs = ml_fuzzy_correction_unit()
%
%   Inputs side [-1 1] (left, right), apf [0 1] (zero, small, med, medbig,
%   big), error [0 1] (zero, nonzero); output correction [-1 1] in units
%   of the largest joint step (BN MBN MN SN Z SP MP MBP BP); ten rules;
%   centre-of-sets defuzzification.
%
%   Example:
%     fs = ml_fuzzy_correction_unit();
%     ml_fuzzy_evaluate(fs, [-1 0.3 0.5])   % -0.3611 = (0.5*-0.25 + 0.4*-0.5)/0.9
  fs = motionlab_mex('fuzzy_correction_unit');
end

%!test
%! % side -1: left = 1; apf 0.3: small = 0.5, med = 0.4; error 0.5: nonzero = 1.
%! % Rules left-small -> SN (-0.25), left-med -> MN (-0.5); centre of sets:
%! fs = ml_fuzzy_correction_unit();
%! assert (ml_fuzzy_evaluate (fs, [-1 0.3 0.5]), (0.5*-0.25 + 0.4*-0.5) / 0.9, 1e-12);
%! assert (fs.inputs, {'side', 'apf', 'error'});
%! assert (fs.outputs, {'correction'});
%!test
%! % mirror symmetry of the rules: the right side gives the opposite correction
%! fs = ml_fuzzy_correction_unit();
%! assert (ml_fuzzy_evaluate (fs, [1 0.3 0.5]), -ml_fuzzy_evaluate (fs, [-1 0.3 0.5]), 1e-12);
%!error <called with too many inputs> ml_fuzzy_correction_unit (1)
%!error <called with too many inputs> ml_fuzzy_correction_unit (1)
