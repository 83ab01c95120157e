#pragma once
// VTK's readers report errors as events (and print them) instead of failing: this observer
// keeps the first message, so callers can turn it into one IoError, and silences the print.
#include <string>

#include <vtkCommand.h>
#include <vtkObject.h>
#include <vtkOutputWindow.h>
#include <vtkSmartPointer.h>

namespace cs::ugrid {

class ErrorCatcher {
 public:
  ErrorCatcher() {
    observer_ = vtkSmartPointer<Observer>::New();
    vtkObject::GlobalWarningDisplayOff();
  }
  ~ErrorCatcher() { vtkObject::GlobalWarningDisplayOn(); }
  ErrorCatcher(const ErrorCatcher&) = delete;
  ErrorCatcher& operator=(const ErrorCatcher&) = delete;

  void watch(vtkObject* o) { o->AddObserver(vtkCommand::ErrorEvent, observer_); }
  [[nodiscard]] bool failed() const { return !observer_->message.empty(); }
  [[nodiscard]] const std::string& first() const { return observer_->message; }

 private:
  struct Observer : vtkCommand {
    static Observer* New() { return new Observer; }
    void Execute(vtkObject*, unsigned long, void* data) override {
      if (!message.empty() || !data) return;
      message = static_cast<const char*>(data);
      // VTK's text starts with where it was raised and may run over lines: keep one line.
      if (const auto nl = message.find('\n'); nl != std::string::npos) message = message.substr(0, nl);
      while (!message.empty() && (message.back() == ' ' || message.back() == '\r')) message.pop_back();
    }
    std::string message;
  };
  vtkSmartPointer<Observer> observer_;
};

}  // namespace cs::ugrid
