// Reading STEP and IGES through XDE (so that colours come along) and BREP directly.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <IGESCAFControl_Reader.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <Quantity_Color.hxx>
#include <STEPCAFControl_Reader.hxx>
#include <Standard_Failure.hxx>
#include <Standard_OutOfMemory.hxx>
#include <TDF_LabelSequence.hxx>
#include <TDocStd_Document.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_ColorTool.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>

#include <cs/io/file_extension.h>
#include <cs/io/io_error.h>
#include <cs/io/isolated_read.h>
#include <cs/io/text_file.h>

#include "cad_impl.h"
#include "shape_transfer.h"

namespace cs::cad {
namespace fs = std::filesystem;
namespace {

using io::lower_extension;

// Open CASCADE prints its own progress and statistics on stdout, where cycleshade prints
// the files it wrote: silence it once.
void silence_open_cascade() {
  static const bool done = [] {
    const Handle(Message_Messenger)& m = Message::DefaultMessenger();
    m->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
    return true;
  }();
  (void)done;
}

// Sends std::cout to nowhere while alive (Open CASCADE reports syntax errors there).
class SilentCout {
 public:
  SilentCout() : saved_(std::cout.rdbuf(nullptr)) {}
  ~SilentCout() {
    std::cout.clear();
    std::cout.rdbuf(saved_);
  }
  SilentCout(const SilentCout&) = delete;
  SilentCout& operator=(const SilentCout&) = delete;

 private:
  std::streambuf* saved_;
};

// The first bytes, to tell a file whose extension lies from a corrupt one.
std::string head_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string s(256, '\0');
  in.read(s.data(), static_cast<std::streamsize>(s.size()));
  s.resize(static_cast<std::size_t>(in.gcount()));
  return s;
}

void check_readable(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) throw io::IoError(file, "no such file");
  if (fs::is_directory(file, ec)) throw io::IoError(file, "is a directory");
  if (!std::ifstream(file, std::ios::binary)) throw io::IoError(file, "cannot be opened for reading");
  if (fs::file_size(file, ec) == 0) throw io::IoError(file, "is empty");
}

std::optional<glm::vec3> colour_of(const Handle(XCAFDoc_ColorTool)& tool, const TopoDS_Shape& s) {
  Quantity_Color c;
  if (tool->GetColor(s, XCAFDoc_ColorSurf, c) || tool->GetColor(s, XCAFDoc_ColorGen, c)) {
    // Quantity_Color keeps linear RGB (what the renderers shade in).
    return glm::vec3(static_cast<float>(c.Red()), static_cast<float>(c.Green()), static_cast<float>(c.Blue()));
  }
  return std::nullopt;
}

struct XdeResult {
  TopoDS_Shape shape;
  ShapeColours colours;  // solids and faces with a colour
};

std::string open_cascade_failed(const Standard_Failure& e) {
  return std::string("Open CASCADE failed: ") + e.DynamicType()->Name() + ": " +
         (e.GetMessageString() ? e.GetMessageString() : "");
}

// Open CASCADE's readers crash, loop or allocate without end on some corrupt files (a null
// curve in a BREP trimmed curve), and its algorithms on the shapes of others (an edge's
// curve projected onto a plane loops in BRepMesh). The file is read in a child process
// under the budget's limits (io::read_isolated), which indexes the shapes as this process
// will, tessellates them at the defaults and sends back shapes, triangulations and colours
// (shape_transfer.h): a crash, a hang or running out of the limits there refuses the file
// by name, and this process never parses it nor meshes it first.
template <class Read>
PackedShapes read_in_child(const fs::path& file, const io::ReadPolicy& policy, const Read& read) {
  io::IsolationLimits limits = io::isolation_limits(file, policy);
  // STEP and IGES read at about 1 MB/s, and the child meshes the part too: occt-misc's
  // terrain.brep (3.3 MiB, one noisy B-spline face) takes over a minute on 2 cores.
  std::error_code ec;
  if (policy.seconds <= 0)
    limits.seconds = std::min(3600.0, 60 + 30 * static_cast<double>(fs::file_size(file, ec)) / (1 << 20));
  const std::string bytes = io::read_isolated(file, "Open CASCADE", limits, [&](io::ChildReport&) {
    try {
      const XdeResult r = read();
      CadModel::Impl probe;  // shares r.shape's faces: their triangulations go along
      probe.file = file;
      probe.shape = r.shape;
      probe.index();
      try {  // a part that does not mesh is still read (for continuity); a loop stops here
        probe.mesh(probe.mesh_parameters({}), false);
      } catch (const io::IoError&) {
      }
      const std::string packed = pack_shapes({r.shape, r.colours, probe.meshed_with});
      (void)unpack_shapes(packed);  // what this process does with them, first where a crash is contained
      return packed;
    } catch (const Standard_OutOfMemory&) {
      throw std::bad_alloc();
    } catch (const Standard_Failure& e) {
      throw io::IoError(file, open_cascade_failed(e));
    }
  });
  try {
    return unpack_shapes(bytes);
  } catch (const std::runtime_error& e) {
    throw io::IoError(file, e.what());
  }
}

// The free shapes of an XDE document as one compound, with the colours of its sub-shapes.
XdeResult shapes_of(const Handle(TDocStd_Document)& doc) {
  XdeResult r;
  const Handle(XCAFDoc_ShapeTool) shapes = XCAFDoc_DocumentTool::ShapeTool(doc->Main());
  const Handle(XCAFDoc_ColorTool) colours = XCAFDoc_DocumentTool::ColorTool(doc->Main());
  TDF_LabelSequence roots;
  shapes->GetFreeShapes(roots);
  BRep_Builder builder;
  TopoDS_Compound all;
  builder.MakeCompound(all);
  for (Standard_Integer i = 1; i <= roots.Length(); ++i) {
    const TopoDS_Shape s = XCAFDoc_ShapeTool::GetShape(roots.Value(i));
    if (s.IsNull()) continue;
    builder.Add(all, s);
    const auto root_colour = colour_of(colours, s);
    for (TopAbs_ShapeEnum kind : {TopAbs_SOLID, TopAbs_FACE})
      for (TopExp_Explorer e(s, kind); e.More(); e.Next())
        if (auto c = colour_of(colours, e.Current())) r.colours.emplace_back(e.Current(), *c);
    if (root_colour) r.colours.emplace_back(s, *root_colour);
  }
  r.shape = all;
  return r;
}

Handle(TDocStd_Document) new_document() {
  Handle(TDocStd_Document) doc;
  XCAFApp_Application::GetApplication()->NewDocument("MDTV-XCAF", doc);
  return doc;
}

XdeResult read_step_unguarded(const fs::path& file) {
  const SilentCout quiet;
  STEPCAFControl_Reader reader;
  reader.SetColorMode(true);
  reader.SetNameMode(false);
  reader.SetLayerMode(false);
  if (reader.ReadFile(file.c_str()) != IFSelect_RetDone) {
    const std::string head = head_of(file);
    if (head.find("ISO-10303-21") == std::string::npos)
      throw io::IoError(file, "not a STEP file (no ISO-10303-21 header)");
    throw io::IoError(file, "corrupt or truncated STEP file (the reader gave up)");
  }
  Handle(TDocStd_Document) doc = new_document();
  if (!reader.Transfer(doc)) throw io::IoError(file, "STEP file holds no shapes that could be transferred");
  XdeResult r = shapes_of(doc);
  doc->Close();
  return r;
}

// An IGES file ends with its Terminate record ('T' in column 73); the reader accepts a
// file cut short and returns what it got, which would show a part with pieces missing.
void check_iges_complete(const fs::path& file) {
  const std::string last = io::last_line(file, 400);
  if (last.size() < 73 || last[72] != 'T')
    throw io::IoError(file, "truncated or not an IGES file (it does not end with a Terminate record)");
}

XdeResult read_iges_unguarded(const fs::path& file) {
  const SilentCout quiet;
  IGESCAFControl_Reader reader;
  reader.SetColorMode(true);
  reader.SetNameMode(false);
  reader.SetLayerMode(false);
  if (reader.ReadFile(file.c_str()) != IFSelect_RetDone)
    throw io::IoError(file, "not a readable IGES file (corrupt, truncated or another format)");
  Handle(TDocStd_Document) doc = new_document();
  if (!reader.Transfer(doc)) throw io::IoError(file, "IGES file holds no shapes that could be transferred");
  XdeResult r = shapes_of(doc);
  doc->Close();
  return r;
}

// IGES files usually hold loose faces: sewn, their common edges become shared (so that
// continuity can be measured across them) and colours follow the faces they were on.
void sew(TopoDS_Shape& shape, ShapeColours& colours) {
  Bnd_Box box;
  BRepBndLib::Add(shape, box, false);
  if (box.IsVoid()) return;
  const double diagonal = std::sqrt(box.SquareExtent());
  std::vector<std::pair<TopoDS_Shape, glm::vec3>> face_colours;
  for (auto it = colours.rbegin(); it != colours.rend(); ++it)  // the parts' first, faces' last
    for (TopExp_Explorer e(it->first, TopAbs_FACE); e.More(); e.Next()) face_colours.emplace_back(e.Current(), it->second);
  BRepBuilderAPI_Sewing sewing(std::max(1e-6, 1e-5 * diagonal));
  sewing.Add(shape);
  sewing.Perform();
  const TopoDS_Shape sewn = sewing.SewedShape();
  if (sewn.IsNull()) return;
  for (auto& [face, colour] : face_colours)
    if (sewing.IsModified(face)) face = sewing.Modified(face);
  shape = sewn;
  colours = std::move(face_colours);
}

PackedShapes read_step(const fs::path& file, const io::ReadPolicy& policy) {
  return read_in_child(file, policy, [&file] { return read_step_unguarded(file); });
}

PackedShapes read_iges(const fs::path& file, const io::ReadPolicy& policy) {
  check_iges_complete(file);
  return read_in_child(file, policy, [&file] {
    XdeResult r = read_iges_unguarded(file);
    sew(r.shape, r.colours);  // in the child too: sewing a hostile file's faces may loop
    return r;
  });
}

PackedShapes read_brep(const fs::path& file, const io::ReadPolicy& policy) {
  if (head_of(file).find("CASCADE Topology") == std::string::npos)
    throw io::IoError(file, "not a BREP file (no 'CASCADE Topology' header)");
  return read_in_child(file, policy, [&file] {
    std::ifstream in(file, std::ios::binary);
    // Open CASCADE's BREP reader loops forever on a truncated file (it ignores a failed
    // stream): make the stream throw at the first read that fails instead.
    in.exceptions(std::ios::failbit | std::ios::badbit);
    XdeResult read;
    BRep_Builder builder;
    const SilentCout quiet;
    try {
      BRepTools::Read(read.shape, in, builder);
    } catch (const std::ios_base::failure&) {
      throw io::IoError(file, "truncated or corrupt BREP file (it ends before its shapes do)");
    }
    if (read.shape.IsNull()) throw io::IoError(file, "corrupt or truncated BREP file");
    return read;
  });
}

}  // namespace

void CadModel::Impl::index() {
  TopExp::MapShapes(shape, TopAbs_SOLID, solids);
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  if (faces.IsEmpty()) {
    const bool has_curves = TopExp_Explorer(shape, TopAbs_EDGE).More();
    throw io::IoError(file, std::string("no faces: the file holds no solids, shells or surfaces, only ") +
                                (has_curves ? "curves" : "points or nothing"));
  }
  TopTools_IndexedMapOfShape all_edges;
  TopExp::MapShapes(shape, TopAbs_EDGE, all_edges);
  for (Standard_Integer i = 1; i <= all_edges.Extent(); ++i)
    if (!BRep_Tool::Degenerated(TopoDS::Edge(all_edges(i)))) edges.Add(all_edges(i));
  TopExp::MapShapesAndAncestors(shape, TopAbs_EDGE, TopAbs_FACE, edge_faces);
  face_solid.assign(static_cast<std::size_t>(faces.Extent()), 0);
  for (Standard_Integer s = 1; s <= solids.Extent(); ++s)
    for (TopExp_Explorer e(solids(s), TopAbs_FACE); e.More(); e.Next())
      if (const Standard_Integer f = faces.FindIndex(e.Current()); f > 0 && face_solid[f - 1] == 0)
        face_solid[static_cast<std::size_t>(f - 1)] = s;
  face_colour.resize(static_cast<std::size_t>(faces.Extent()));

  Bnd_Box box;
  BRepBndLib::Add(shape, box, false);
  if (box.IsVoid()) throw io::IoError(file, "the faces have no extent (empty or infinite bounding box)");
  double x0, y0, z0, x1, y1, z1;
  box.Get(x0, y0, z0, x1, y1, z1);
  bounds = {{x0, y0, z0}, {x1, y1, z1}};
  if (!std::isfinite(bounds.radius()) || bounds.radius() > 1e12)
    throw io::IoError(file, "the faces are unbounded or absurdly large (infinite surfaces?)");
}

CadModel CadModel::read(const fs::path& file, const io::ReadPolicy& policy) {
  check_readable(file);
  silence_open_cascade();
  auto impl = std::make_shared<Impl>();
  impl->file = file;
  const std::string ext = lower_extension(file);
  ShapeColours colours;
  try {
    PackedShapes read;
    if (ext == ".step" || ext == ".stp") read = read_step(file, policy);
    else if (ext == ".iges" || ext == ".igs") read = read_iges(file, policy);
    else if (ext == ".brep" || ext == ".brp") read = read_brep(file, policy);
    else throw io::IoError(file, "not a CAD file (expected .step, .stp, .iges, .igs or .brep)");
    impl->shape = read.shape;
    colours = std::move(read.colours);
    if (impl->shape.IsNull()) throw io::IoError(file, "no shapes");
    impl->index();
    impl->meshed_with = read.meshed_with;  // by the child (read_in_child)
  } catch (const Standard_Failure& e) {
    throw io::IoError(file, open_cascade_failed(e));
  }
  // Face colours win over solid colours, which win over the whole part's.
  for (auto it = colours.rbegin(); it != colours.rend(); ++it) {
    const TopoDS_Shape& s = it->first;
    if (s.ShapeType() == TopAbs_FACE) continue;
    for (TopExp_Explorer e(s, TopAbs_FACE); e.More(); e.Next())
      if (const Standard_Integer f = impl->faces.FindIndex(e.Current()); f > 0)
        impl->face_colour[static_cast<std::size_t>(f - 1)] = it->second;
  }
  for (const auto& [s, c] : colours)
    if (s.ShapeType() == TopAbs_FACE)
      if (const Standard_Integer f = impl->faces.FindIndex(s); f > 0) impl->face_colour[static_cast<std::size_t>(f - 1)] = c;
  return CadModel(std::move(impl));
}

CadModel::CadModel(std::shared_ptr<Impl> impl) : impl_(std::move(impl)) {}
CadModel::~CadModel() = default;
CadModel::CadModel(CadModel&&) noexcept = default;
CadModel& CadModel::operator=(CadModel&&) noexcept = default;

int CadModel::solid_count() const { return impl_->solids.Extent(); }
int CadModel::face_count() const { return impl_->faces.Extent(); }
int CadModel::edge_count() const { return impl_->edges.Extent(); }
geom::Bounds CadModel::bounds() const { return impl_->bounds; }
const std::vector<std::string>& CadModel::warnings() const { return impl_->warnings; }

}  // namespace cs::cad
