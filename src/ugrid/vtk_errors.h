#pragma once
// VTK's readers report errors as events instead of failing: this observer keeps the first
// message, so callers can turn it into one IoError. (An object with an error observer does
// not print its errors; VTK's global warning switch must stay on, or no event is sent.)
#include <filesystem>
#include <string>

#include <cs/io/grid_data.h>
#include <cs/io/io_error.h>

#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkLogger.h>
#include <vtkObject.h>
#include <vtkSmartPointer.h>

namespace cs::ugrid {

class ErrorCatcher {
 public:
  // VTK's objects without an observer (its compressors, XML elements) log their errors to
  // stderr through vtkLogger: turned off, so the program's one line is the only one.
  ErrorCatcher() : observer_(vtkSmartPointer<Observer>::New()) { vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF); }
  ErrorCatcher(const ErrorCatcher&) = delete;
  ErrorCatcher& operator=(const ErrorCatcher&) = delete;

  void watch(vtkObject* o) { o->AddObserver(vtkCommand::ErrorEvent, observer_); }
  [[nodiscard]] vtkCommand* observer() const { return observer_; }
  [[nodiscard]] bool failed() const { return !observer_->message.empty(); }
  [[nodiscard]] const std::string& first() const { return observer_->message; }

 private:
  struct Observer : vtkCommand {
    static Observer* New() { return new Observer; }
    void Execute(vtkObject*, unsigned long, void* data) override {
      if (!message.empty() || !data) return;
      // "ERROR: In file, line N\nvtkClass (0x...): what went wrong\n\n": keep what went wrong.
      std::string text = static_cast<const char*>(data);
      std::size_t at = 0;
      while (at < text.size()) {
        const std::size_t end = std::min(text.find('\n', at), text.size());
        std::string line = text.substr(at, end - at);
        at = end + 1;
        if (line.empty() || line.rfind("ERROR: In", 0) == 0 || line.rfind("Warning: In", 0) == 0) continue;
        if (const auto p = line.find("): "); p != std::string::npos && line.rfind("vtk", 0) == 0) line = line.substr(p + 3);
        message = line;
        break;
      }
      if (message.empty()) message = "an error without a message";
    }
    std::string message;
  };
  vtkSmartPointer<Observer> observer_;
};

// Reads `file` with VTK: the XML reader where `xml`, else the legacy one; every error
// either raises (itself, its parsers, its pipeline) becomes one IoError naming the file.
// Also the common checks before: missing, a directory, empty.
template <class XmlReader, class LegacyReader, class Output>
vtkSmartPointer<Output> read_with_vtk(const std::filesystem::path& file, bool xml) {
  io::check_readable_file(file);
  ErrorCatcher errors;
  vtkSmartPointer<Output> out;
  const auto run = [&](auto& reader) {
    errors.watch(reader);
    errors.watch(reader->GetExecutive());
    reader->SetFileName(file.c_str());
    reader->Update();
    out = reader->GetOutput();
  };
  if (xml) {
    vtkNew<XmlReader> r;
    r->SetReaderErrorObserver(errors.observer());  // the XML and data parsers' own errors
    r->SetParserErrorObserver(errors.observer());
    run(r);
  } else {
    vtkNew<LegacyReader> r;
    run(r);
  }
  if (errors.failed()) throw io::IoError(file, "VTK could not read it: " + errors.first());
  return out;
}

}  // namespace cs::ugrid
