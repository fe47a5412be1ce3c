function args = build_mex (varargin)
% BUILD_MEX  Build motionlab's MEX gateway with MATLAB's mex (or Octave's).
%
%   build_mex ()                 compiles the core (core/src) and the gateway
%                                (bindings/octave/mex) into motionlab_mex.<mexext>
%                                in bindings/octave/inst, beside the ml_*.m wrappers
%   build_mex ('outdir', D)      writes the MEX file into folder D instead
%   build_mex ('core_lib', L)    links a prebuilt static core L (libmotionlab_core.a
%                                of `cmake --build build`) instead of compiling core/src
%   build_mex ('eigen', I)       Eigen's include folder (default /usr/include/eigen3,
%                                or $EIGEN_INCLUDE)
%   build_mex ('nlopt', {...})   NLopt's link arguments (default {'-lnlopt'}, or
%                                {'-L<dir>', '-lnlopt'} from $NLOPT_LIBDIR)
%   build_mex ('renderer', true) also builds the ml_plot_* module (needs libpng and
%                                FreeType; off by default)
%   args = build_mex ('dry_run', true)  returns the argument list of the mex call
%                                without compiling
%   build_mex ('target', T)      'matlab' or 'octave': the tool to build for (default:
%                                the one running); with dry_run, shows the other's call
%
% The gateway uses only the documented MEX C API (mex.h: mxArray, mx*, mex*) and
% the separate-complex storage of MATLAB R2017b (-R2017b), so the same sources
% build under MATLAB's mex and Octave's (mkoctfile --mex). Tested: Octave 7, in
% CI. Not tested: MATLAB (no licence on the build machine).
%
% Example (MATLAB or Octave, from the repository's root):
%   build_mex ();                      % a few minutes: the whole core compiles
%   addpath (fullfile (pwd, 'bindings', 'octave', 'inst'));
%   ml_arm_fk (ml_planar_arm ([1 1]), [0 pi/2])   % the arm's joint points

  here = fileparts (mfilename ('fullpath'));
  root = fileparts (fileparts (here));
  is_octave = exist ('OCTAVE_VERSION', 'builtin') ~= 0;

  opt = struct ('outdir', fullfile (here, 'inst'), 'core_lib', '', ...
                'eigen', getenv ('EIGEN_INCLUDE'), 'nlopt', {{}}, ...
                'renderer', false, 'dry_run', false, 'target', '');
  if mod (numel (varargin), 2) ~= 0
    error ('motionlab:invalidArgument', 'build_mex: options come as name/value pairs');
  end
  for k = 1:2:numel (varargin)
    name = varargin{k};
    if ~ischar (name) || ~isfield (opt, name)
      error ('motionlab:invalidArgument', 'build_mex: unknown option ''%s''', num2str (name));
    end
    opt.(name) = varargin{k + 1};
  end
  if isempty (opt.target)
    if is_octave, opt.target = 'octave'; else, opt.target = 'matlab'; end
  end
  if ~any (strcmp (opt.target, {'matlab', 'octave'}))
    error ('motionlab:invalidArgument', 'build_mex: target must be ''matlab'' or ''octave''');
  end
  if isempty (opt.eigen), opt.eigen = '/usr/include/eigen3'; end
  if isempty (opt.nlopt)
    libdir = getenv ('NLOPT_LIBDIR');
    if isempty (libdir), opt.nlopt = {'-lnlopt'}; else, opt.nlopt = {['-L' libdir], '-lnlopt'}; end
  end
  if ischar (opt.nlopt), opt.nlopt = {opt.nlopt}; end
  if ~opt.dry_run && ~exist (fullfile (opt.eigen, 'Eigen', 'Core'), 'file')
    error ('motionlab:invalidArgument', ...
           'build_mex: eigen: no Eigen/Core under ''%s'' (give ''eigen'', INCLUDE_FOLDER)', opt.eigen);
  end
  if ~isempty (opt.core_lib) && ~opt.dry_run && ~exist (opt.core_lib, 'file')
    error ('motionlab:invalidArgument', 'build_mex: core_lib: no file ''%s''', opt.core_lib);
  end

  % Sources: every gateway module (the render module only with the renderer),
  % plus the core's sources unless a prebuilt core is linked.
  mex_src = list_sources (fullfile (root, 'bindings', 'octave', 'mex'));
  if ~opt.renderer
    mex_src = mex_src(cellfun (@isempty, strfind (mex_src, 'render')));
  end
  inc = {['-I' fullfile(root, 'core', 'include')], ['-I' opt.eigen]};
  if isempty (opt.core_lib)
    core = list_sources (fullfile (root, 'core', 'src'));
    inc{end + 1} = ['-I' fullfile(root, 'core', 'src')];
  else
    core = {opt.core_lib};
  end
  libs = opt.nlopt;
  if opt.renderer
    core = [core, list_sources(fullfile (root, 'core', 'render'))];
    inc{end + 1} = ['-I' fullfile(root, 'core', 'render')];
    inc{end + 1} = '-I/usr/include/freetype2';
    libs = [libs, {'-lpng', '-lfreetype', '-ldl'}];
  end

  if strcmp (opt.target, 'matlab')
    % -R2017b: the separate-complex API (mxGetPr) the gateway is written for.
    if ispc
      flags = {'COMPFLAGS=$COMPFLAGS /std:c++17 /DNDEBUG'};
    else
      flags = {'CXXFLAGS=$CXXFLAGS -std=c++17 -DNDEBUG'};
    end
    args = [{'-R2017b', '-outdir', opt.outdir, '-output', 'motionlab_mex'}, flags, inc, ...
            mex_src, core, libs];
  else
    % Octave's mex passes its options to mkoctfile --mex; CXXFLAGS comes from
    % the environment (set below for the call).
    args = [{'-o', fullfile(opt.outdir, ['motionlab_mex.' mexext_of(opt.target)])}, inc, ...
            mex_src, core, libs];
  end
  if opt.dry_run
    return;
  end
  if ~exist (opt.outdir, 'dir'), mkdir (opt.outdir); end
  if strcmp (opt.target, 'octave')
    % try/catch rather than unwind_protect: the file must parse in MATLAB too.
    old = getenv ('CXXFLAGS');
    flags = regexprep (strtrim (mkoctfile ('-p', 'CXXFLAGS')), '(^|\s)-g(\s|$)', ' ');
    setenv ('CXXFLAGS', [flags ' -std=c++17 -DNDEBUG']);
    try
      mex (args{:});
    catch err
      setenv ('CXXFLAGS', old);
      rethrow (err);
    end
    setenv ('CXXFLAGS', old);
  else
    mex (args{:});
  end
  if nargout == 0
    clear args;
  end
end

function files = list_sources (folder)
  d = dir (fullfile (folder, '*.cpp'));
  names = sort ({d.name});
  files = cellfun (@(n) fullfile (folder, n), names, 'UniformOutput', false);
end

function e = mexext_of (target)
  if strcmp (target, 'octave')
    e = 'mex';
  else
    e = mexext ();
  end
end
