#include "Core/Verification/CvodesIntegrator.h"

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "Core/Common/Error.h"

namespace spacetime {

struct CvodesIntegrator::Handles {
  RightHandSide rightHandSide;
  std::string message;  // CVODES's last error message
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver linearSolver = nullptr;
  void* memory = nullptr;
  ~Handles() {
    if (memory) CVodeFree(&memory);
    if (linearSolver) SUNLinSolFree(linearSolver);
    if (matrix) SUNMatDestroy(matrix);
    if (y) N_VDestroy(y);
    if (context) SUNContext_Free(&context);
  }
};

namespace {

void check(int flag, const char* call) {
  if (flag < 0) throw Error(std::string("ForwardDynamicsVerifier: CVODES ") + call + " failed (flag " + std::to_string(flag) + ")");
}

int rightHandSideOf(realtype t, N_Vector y, N_Vector ydot, void* userData) {
  const auto& f = *static_cast<const CvodesIntegrator::RightHandSide*>(userData);
  try {
    return f(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  } catch (...) {
    return -1;  // an exception must not cross CVODES's C frames
  }
}

void errorHandlerOf(int, const char*, const char* function, char* message, void* userData) {
  *static_cast<std::string*>(userData) = std::string(function) + ": " + message;
}

}  // namespace

CvodesIntegrator::CvodesIntegrator(const Settings& settings, RightHandSide rightHandSide, double t0,
                                   const Eigen::VectorXd& y0)
    : handles_(std::make_unique<Handles>()) {
  Handles& h = *handles_;
  h.rightHandSide = std::move(rightHandSide);
  const auto size = static_cast<sunindextype>(y0.size());
  check(SUNContext_Create(nullptr, &h.context), "SUNContext_Create");
  h.y = N_VNew_Serial(size, h.context);
  if (!h.y) throw Error("ForwardDynamicsVerifier: CVODES N_VNew_Serial failed");
  realtype* y = N_VGetArrayPointer(h.y);
  for (sunindextype i = 0; i < size; ++i) y[i] = y0[i];
  h.memory = CVodeCreate(settings.adams ? CV_ADAMS : CV_BDF, h.context);
  if (!h.memory) throw Error("ForwardDynamicsVerifier: CVodeCreate failed");
  check(CVodeSetErrHandlerFn(h.memory, errorHandlerOf, &h.message), "CVodeSetErrHandlerFn");
  check(CVodeInit(h.memory, rightHandSideOf, t0, h.y), "CVodeInit");
  check(CVodeSetUserData(h.memory, &h.rightHandSide), "CVodeSetUserData");
  check(CVodeSStolerances(h.memory, settings.relativeTolerance, settings.absoluteTolerance), "CVodeSStolerances");
  h.matrix = SUNDenseMatrix(size, size, h.context);
  h.linearSolver = h.matrix ? SUNLinSol_Dense(h.y, h.matrix, h.context) : nullptr;
  if (!h.linearSolver) throw Error("ForwardDynamicsVerifier: CVODES's dense linear solver could not be created");
  check(CVodeSetLinearSolver(h.memory, h.linearSolver, h.matrix), "CVodeSetLinearSolver");
  check(CVodeSetMaxNumSteps(h.memory, settings.maxNumSteps), "CVodeSetMaxNumSteps");
  if (settings.maxStep > 0) check(CVodeSetMaxStep(h.memory, settings.maxStep), "CVodeSetMaxStep");
}

CvodesIntegrator::~CvodesIntegrator() = default;

int CvodesIntegrator::advance(double tout, double stopTime, double& reached) {
  check(CVodeSetStopTime(handles_->memory, stopTime), "CVodeSetStopTime");
  handles_->message.clear();
  realtype t = reached;
  const int flag = CVode(handles_->memory, tout, handles_->y, &t, CV_NORMAL);
  reached = t;
  return flag;
}

void CvodesIntegrator::restart(double t, const Eigen::VectorXd& y0) {
  realtype* y = N_VGetArrayPointer(handles_->y);
  for (Eigen::Index i = 0; i < y0.size(); ++i) y[i] = y0[i];
  check(CVodeReInit(handles_->memory, t, handles_->y), "CVodeReInit");
}

const double* CvodesIntegrator::state() const { return N_VGetArrayPointer(handles_->y); }

const std::string& CvodesIntegrator::lastMessage() const { return handles_->message; }

void CvodesIntegrator::addStatisticsTo(IntegratorStatistics& s) const {
  void* memory = handles_->memory;
  long v = 0;
  if (CVodeGetNumSteps(memory, &v) == CV_SUCCESS) s.steps += v;
  if (CVodeGetNumRhsEvals(memory, &v) == CV_SUCCESS) s.rhsEvaluations += v;
  if (CVodeGetNumLinRhsEvals(memory, &v) == CV_SUCCESS) s.rhsEvaluations += v;
  if (CVodeGetNumJacEvals(memory, &v) == CV_SUCCESS) s.jacobianEvaluations += v;
  if (CVodeGetNumErrTestFails(memory, &v) == CV_SUCCESS) s.errorTestFailures += v;
  if (CVodeGetNumNonlinSolvConvFails(memory, &v) == CV_SUCCESS) s.nonlinearConvergenceFailures += v;
}

}  // namespace spacetime
