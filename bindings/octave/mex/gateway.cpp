// The one MEX entry point: motionlab_mex(command, args...). C++ exceptions
// are caught here and turned into Octave/MATLAB errors with an identifier;
// the error is raised only after the try block so no C++ object is skipped
// by the non-local exit of the error call. Element indices in the message
// are shifted to Octave's 1-based counting here, once (one_based.hpp).
#include <cstring>
#include <exception>
#include <new>
#include <string>

#include "mexutil.hpp"
#include "one_based.hpp"

void mexFunction(int nlhs, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  std::string id, msg;
  bool translate = false;  // the core's validation text; a runtime error carries Octave's own
  try {
    if (nrhs < 1 || !mxIsChar(prhs[0]))
      throw std::invalid_argument("command: first argument must be the command name");
    const std::string cmd = motionlab_mex::arg_string(prhs[0], "command");
    if (cmd == "commands") {
      const auto& table = motionlab_mex::handlers();
      mxArray* cell = mxCreateCellMatrix(table.size(), 1);
      mwIndex i = 0;
      for (const auto& kv : table) mxSetCell(cell, i++, mxCreateString(kv.first.c_str()));
      plhs[0] = cell;
      return;
    }
    auto it = motionlab_mex::handlers().find(cmd);
    if (it == motionlab_mex::handlers().end())
      throw std::invalid_argument("command: unknown command '" + cmd + "'");
    it->second(nlhs, plhs, nrhs - 1, prhs + 1);
    return;
  } catch (const std::invalid_argument& e) {
    id = "motionlab:invalidArgument";
    msg = e.what();
    translate = true;
  } catch (const std::bad_alloc&) {
    id = "motionlab:outOfMemory";
    msg = "out of memory";
  } catch (const std::exception& e) {
    id = "motionlab:runtimeError";
    msg = e.what();
  } catch (...) {
    id = "motionlab:runtimeError";
    msg = "unknown error";
  }
  // The core counts from 0 ("lengths[1]" is the second link); Octave users
  // count from 1: "lengths(2)". A failure of the translation itself (no
  // memory) leaves the core's text.
  if (translate) {
    try {
      msg = motionlab_mex::one_based_message(msg);
    } catch (...) {
    }
  }
  // Raised through the interpreter's own error(struct) so the message is
  // the core's ("lengths: must ..."), as in Python apart from the indices,
  // without the "motionlab_mex: " prefix that mexErrMsgIdAndTxt adds. It
  // does not return.
  const char* fields[] = {"message", "identifier"};
  mxArray* err = mxCreateStructMatrix(1, 1, 2, fields);
  mxSetField(err, 0, "message", mxCreateString(msg.c_str()));
  mxSetField(err, 0, "identifier", mxCreateString(id.c_str()));
  mexCallMATLAB(0, nullptr, 1, &err, "error");
  // "%s" keeps '%' in messages from being read as format directives.
  mexErrMsgIdAndTxt(id.c_str(), "%s", msg.c_str());
}
