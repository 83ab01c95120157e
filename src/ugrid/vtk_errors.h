#pragma once
// VTK's readers report errors as events instead of failing: this observer keeps the first
// message, so callers can turn it into one IoError. (An object with an error observer does
// not print its errors; VTK's global warning switch must stay on, or no event is sent.)
#include <exception>
#include <filesystem>
#include <functional>
#include <string>
#include <type_traits>

#include <cs/io/grid_data.h>
#include <cs/io/io_error.h>
#include <cs/io/isolated_read.h>
#include <cs/io/read_policy.h>

#include "vtk_legacy_cells.h"
#include "vtk_xml_counts.h"

#include <vtkAlgorithm.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>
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

// Forwards an algorithm's progress events to a callback: those strictly between 0 and 1, since
// VTK's XML readers also send a 1 and 0s around their passes, and 1 from finished(). An
// exception from the callback (a cancelled read) is never thrown through VTK: it asks the
// algorithm to stop and is kept for rethrow() once VTK has returned.
class ProgressForwarder {
 public:
  explicit ProgressForwarder(std::function<void(double)> progress) : observer_(vtkSmartPointer<Observer>::New()) {
    observer_->progress = std::move(progress);
  }
  void watch(vtkAlgorithm* a) {
    if (observer_->progress) a->AddObserver(vtkCommand::ProgressEvent, observer_);
  }
  void rethrow() const {
    if (observer_->error) std::rethrow_exception(observer_->error);
  }
  void finished() const {
    if (observer_->progress) observer_->progress(1.0);
  }

 private:
  struct Observer : vtkCommand {
    static Observer* New() { return new Observer; }
    void Execute(vtkObject* caller, unsigned long, void* data) override {
      if (error || !data) return;
      const double fraction = *static_cast<const double*>(data);
      if (!(fraction > 0 && fraction < 1)) return;
      try {
        progress(fraction);
      } catch (...) {
        error = std::current_exception();
        if (auto* a = vtkAlgorithm::SafeDownCast(caller)) a->SetAbortExecute(1);
      }
    }
    std::function<void(double)> progress;
    std::exception_ptr error;
  };
  vtkSmartPointer<Observer> observer_;
};

// Reads `file` with VTK: the XML reader where `xml`, else the legacy one; every error
// either raises (itself, its parsers, its pipeline) becomes one IoError naming the file.
// Also the common checks before: missing, a directory, empty. `progress` (may be empty)
// hears the reader's progress. VTK's readers crash on some corrupt files, so the file is
// read in a child process (io::read_isolated, under `policy`'s memory budget) and the dataset
// comes back as VTK XML with raw arrays, read here from memory.
template <class XmlReader, class LegacyReader, class Output>
vtkSmartPointer<Output> read_with_vtk(const std::filesystem::path& file, bool xml, const io::ReadPolicy& policy,
                                      const std::function<void(double)>& progress = {}) {
  io::check_readable_file(file);
  if (xml) check_vtk_xml_counts(file, policy);
  if (!xml) check_vtk_legacy_cells(file);
  const auto read_here = [&](io::ChildReport& report) {
    ErrorCatcher errors;
    ProgressForwarder forward([&](double f) { report.progress(0.9 * f); });
    vtkSmartPointer<Output> out;
    const auto run = [&](auto& reader) {
      errors.watch(reader);
      errors.watch(reader->GetExecutive());
      forward.watch(reader);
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
    if (!out) throw io::IoError(file, "VTK could not read it: no dataset");
    // Sent back as VTK XML with raw appended arrays, uncompressed: read back here by
    // copying them, not by parsing.
    using Writer = std::conditional_t<std::is_same_v<Output, vtkPolyData>, vtkXMLPolyDataWriter, vtkXMLUnstructuredGridWriter>;
    vtkNew<Writer> writer;
    writer->SetInputData(out);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToNone();
    writer->SetHeaderTypeToUInt64();
    writer->WriteToOutputStringOn();
    if (!writer->Write()) throw io::IoError(file, "the data VTK read could not be sent back");
    return writer->GetOutputString();
  };
  const std::string bytes = io::read_isolated(file, "VTK", io::isolation_limits(file, policy), read_here,
                                              {progress, nullptr});
  ErrorCatcher errors;
  vtkNew<XmlReader> reader;
  errors.watch(reader);
  reader->SetReaderErrorObserver(errors.observer());
  reader->ReadFromInputStringOn();
  reader->SetInputString(bytes);
  reader->Update();
  vtkSmartPointer<Output> out = Output::SafeDownCast(reader->GetOutput());
  if (errors.failed() || !out) throw io::IoError(file, "the data VTK read came back malformed: " + errors.first());
  if (progress) progress(1.0);
  return out;
}

}  // namespace cs::ugrid
