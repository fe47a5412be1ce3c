"""The MEX gateway (bindings/octave/mex) is written against MATLAB's documented
MEX C API only, so that bindings/octave/build_mex.m can build it with MATLAB's
mex as well as Octave's: every mx*/mex* name it uses is a documented one, and
nothing of Octave's own C++ API (oct.h, octave_value, octave:: ...) appears.
MATLAB itself is not available here; this is what can be checked without it.
"""
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
MEX = ROOT / "bindings" / "octave" / "mex"
SOURCES = sorted(MEX.glob("*.cpp")) + sorted(MEX.glob("*.hpp"))

# MATLAB's documented C Matrix API and MEX library (R2017b separate-complex
# API, plus the typed accessors of R2018a), as listed in its external
# interfaces reference. mxGetProperty reads a public property of a classdef
# object (the handle classes' handle_, bindings/octave/mex/handles.cpp).
DOCUMENTED = set("""
mxArray mxREAL mxCOMPLEX mxLogical mxChar mxClassID mxComplexity
mxDOUBLE_CLASS mxSINGLE_CLASS mxLOGICAL_CLASS mxCHAR_CLASS mxCELL_CLASS mxSTRUCT_CLASS
mxFUNCTION_CLASS mxUNKNOWN_CLASS mxINT8_CLASS mxUINT8_CLASS mxINT16_CLASS mxUINT16_CLASS
mxINT32_CLASS mxUINT32_CLASS mxINT64_CLASS mxUINT64_CLASS
mxGetPr mxGetPi mxSetPr mxSetPi mxGetData mxSetData mxGetM mxGetN mxSetM mxSetN
mxGetNumberOfElements mxGetNumberOfDimensions mxGetDimensions mxSetDimensions mxGetElementSize
mxGetClassID mxGetClassName mxIsClass mxIsDouble mxIsSingle mxIsComplex mxIsNumeric
mxIsLogical mxIsLogicalScalar mxIsLogicalScalarTrue mxIsChar mxIsCell mxIsStruct mxIsEmpty
mxIsSparse mxIsInt8 mxIsUint8 mxIsInt16 mxIsUint16 mxIsInt32 mxIsUint32 mxIsInt64 mxIsUint64
mxIsFinite mxIsInf mxIsNaN mxGetInf mxGetNaN mxGetEps mxIsScalar mxGetScalar
mxGetLogicals mxGetChars mxGetString mxArrayToString mxArrayToUTF8String
mxCreateDoubleMatrix mxCreateDoubleScalar mxCreateNumericMatrix mxCreateNumericArray
mxCreateLogicalMatrix mxCreateLogicalArray mxCreateLogicalScalar mxCreateString
mxCreateCharArray mxCreateCharMatrixFromStrings mxCreateCellMatrix mxCreateCellArray
mxCreateStructMatrix mxCreateStructArray mxCreateSparse mxGetIr mxGetJc mxGetNzmax
mxGetCell mxSetCell mxGetField mxSetField mxGetFieldByNumber mxSetFieldByNumber
mxGetNumberOfFields mxGetFieldNameByNumber mxGetFieldNumber mxAddField mxRemoveField
mxDuplicateArray mxDestroyArray mxMalloc mxCalloc mxRealloc mxFree mxCalcSingleSubscript
mxGetDoubles mxSetDoubles mxGetComplexDoubles mxGetUint8s mxGetInt32s mxGetUint32s
mxGetInt64s mxGetUint64s mxGetSingles
mexFunction mexErrMsgTxt mexErrMsgIdAndTxt mexWarnMsgTxt mexWarnMsgIdAndTxt mexPrintf
mexCallMATLAB mexCallMATLABWithTrap mexEvalString mexEvalStringWithTrap mexGetVariable
mexGetVariablePtr mexPutVariable mexAtExit mexLock mexUnlock mexIsLocked
mexMakeArrayPersistent mexMakeMemoryPersistent mexFunctionName mexIsGlobal
mxGetProperty
""".split())

NAME = re.compile(r"\b(?:mx|mex)[A-Z][A-Za-z0-9_]*")
OCTAVE_ONLY = re.compile(r"#\s*include\s*[<\"](?:oct|octave/)[^>\"]*[>\"]|\boctave_value\b|\boctave::|\bDEFUN_DLD\b|\bOCTAVE_[A-Z_]+\b")


def _code(path: Path) -> str:
    # Comments may mention Octave; only code counts.
    text = path.read_text(encoding="utf-8")
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    return re.sub(r"//[^\n]*", "", text)


def test_there_are_gateway_sources():
    names = {p.name for p in SOURCES}
    assert "gateway.cpp" in names and len([n for n in names if n.startswith("mod_")]) >= 10


@pytest.mark.parametrize("path", SOURCES, ids=[p.name for p in SOURCES])
def test_only_documented_mex_api(path):
    used = set(NAME.findall(_code(path)))
    assert used <= DOCUMENTED, f"{path.name} uses names outside MATLAB's documented MEX API: {sorted(used - DOCUMENTED)}"


@pytest.mark.parametrize("path", SOURCES, ids=[p.name for p in SOURCES])
def test_no_octave_only_api(path):
    hits = OCTAVE_ONLY.findall(_code(path))
    assert not hits, f"{path.name} uses Octave's own API: {hits}"


def test_the_check_catches_an_octave_call():
    # The two patterns do catch what they are for.
    assert OCTAVE_ONLY.search("#include <oct.h>\noctave_value v;")
    assert set(NAME.findall("mxGetPr(a); mxIsFunctionHandle(b);")) - DOCUMENTED == {"mxIsFunctionHandle"}


def test_build_mex_lists_every_gateway_source():
    # build_mex.m collects the sources by folder, so a new mod_*.cpp needs no
    # edit there; the script must not name files one by one.
    text = (ROOT / "bindings" / "octave" / "build_mex.m").read_text(encoding="utf-8")
    assert "list_sources (fullfile (root, 'bindings', 'octave', 'mex'))" in text
    assert not re.search(r"mod_\w+\.cpp", text)


def test_build_mex_is_matlab_syntax():
    # The script must parse in MATLAB: none of Octave's own syntax in its code
    # (strings and comments stripped; the script uses no transpose quote).
    text = (ROOT / "bindings" / "octave" / "build_mex.m").read_text(encoding="utf-8")
    code = "\n".join(re.sub(r"'(?:[^'\n]|'')*'", "''", line).split("%")[0] for line in text.splitlines())
    for token in (r"\bunwind_protect\b", r"\bend(?:function|if|for|while|switch|_try_catch)\b", r"!=",
                  r"\+\+", r"\+=", r"^\s*#", r"\bprintf\s*\(", r'"'):
        assert not re.search(token, code, flags=re.M), f"Octave-only syntax in build_mex.m: {token}"
