#pragma once
/** @file
 * @brief VtkErrors: VTK's first error message of an algorithm, kept (to be
 *  reported with the file it concerns) instead of printed by VTK.
 */
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkLogger.h>
#include <vtkOutputWindow.h>

#include <string>

namespace dem {

struct VtkErrors {
  std::string first;
  /** @brief Observes `algorithm`'s error (and, optionally, warning) events.
   *  VTK prints nothing itself from then on: the errors of the objects an
   *  algorithm uses inside (a zlib decompressor) would reach standard error
   *  unobserved; the program reports the algorithm's own first error. */
  void watch(vtkObject* algorithm, bool warnings = false) {
    vtkOutputWindow::GetInstance()->SetDisplayModeToNever();
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
    callback_->SetCallback(&VtkErrors::on_error);
    callback_->SetClientData(this);
    algorithm->AddObserver(vtkCommand::ErrorEvent, callback_);
    if (warnings) algorithm->AddObserver(vtkCommand::WarningEvent, callback_);
  }

 private:
  static void on_error(vtkObject*, unsigned long, void* self, void* call_data) {
    auto* me = static_cast<VtkErrors*>(self);
    if (me->first.empty() && call_data) me->first = static_cast<const char*>(call_data);
  }
  vtkNew<vtkCallbackCommand> callback_;
};

}  // namespace dem
