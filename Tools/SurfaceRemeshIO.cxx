// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "SurfaceRemeshIO.h"

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkDataSet.h"
#include "vtkDataSetReader.h"
#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkOBJWriter.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPLYReader.h"
#include "vtkPLYWriter.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"
#include "vtkPolyDataWriter.h"
#include "vtkSTLReader.h"
#include "vtkSTLWriter.h"
#include "vtkSmartPointer.h"
#include "vtkXMLGenericDataObjectReader.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <functional>
#include <iterator>
#include <memory>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace
{
//------------------------------------------------------------------------------
// "ERROR: In /path/file.cxx, line 12\nvtkClass (0x1234): what" -> "what",
// on one line, printable, at most 300 characters (readers quote file bytes).
std::string CleanMessage(const std::string& text)
{
  std::string message = text;
  const auto close = message.find("): ");
  if (close != std::string::npos)
  {
    message = message.substr(close + 3);
  }
  std::string clean;
  for (char c : message)
  {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n' || c == '\t' || c == '\r')
    {
      clean += ' ';
    }
    else if (u >= 0x20 && u < 0x7f)
    {
      clean += c;
    }
    else if (clean.empty() || clean.back() != '?')
    {
      clean += '?';
    }
  }
  while (!clean.empty() && std::isspace(static_cast<unsigned char>(clean.back())))
  {
    clean.pop_back();
  }
  if (clean.size() > 300)
  {
    clean = clean.substr(0, 297) + "...";
  }
  return clean;
}

//------------------------------------------------------------------------------
// Keeps VTK's messages instead of printing them, so the tool can say one
// clear sentence (and tests can assert on it).
class CaptureWindow : public vtkOutputWindow
{
public:
  static CaptureWindow* New();
  vtkTypeMacro(CaptureWindow, vtkOutputWindow);

  void DisplayText(const char* text) override
  {
    if (!text)
    {
      return;
    }
    std::string message = CleanMessage(text);
    switch (this->GetCurrentMessageType())
    {
      case MESSAGE_TYPE_ERROR:
        this->Captured.Errors.push_back(message);
        break;
      case MESSAGE_TYPE_WARNING:
      case MESSAGE_TYPE_GENERIC_WARNING:
        this->Captured.Warnings.push_back(message);
        break;
      default:
        break;
    }
  }

  surface_remesh::Messages Captured;
};
vtkStandardNewMacro(CaptureWindow);

CaptureWindow* Window = nullptr;

//------------------------------------------------------------------------------
std::string Lower(std::string text)
{
  std::transform(text.begin(),
    text.end(),
    text.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

//------------------------------------------------------------------------------
bool EndsWith(const std::string& text, const std::string& suffix)
{
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

//------------------------------------------------------------------------------
// Binary STL carries its triangle count: a file shorter than it claims is
// truncated (vtkSTLReader would silently read what is there).
bool CheckStl(const std::string& path, long size, std::string& error)
{
  std::ifstream file(path, std::ios::binary);
  char head[512] = {};
  file.read(head, sizeof(head));
  const std::streamsize got = file.gcount();
  const std::string text(head, static_cast<std::size_t>(got));
  const bool ascii =
    Lower(text.substr(0, 5)) == "solid" &&
    (text.find("facet") != std::string::npos || text.find("endsolid") != std::string::npos);
  if (ascii)
  {
    return true;
  }
  if (size < 84)
  {
    error = "not a valid STL file: " + std::to_string(size) +
            " bytes is shorter than a binary STL header (84 bytes) and it is not ASCII STL";
    return false;
  }
  std::uint32_t count = 0;
  std::memcpy(&count, head + 80, 4);
  const long expected = 84 + 50L * static_cast<long>(count);
  if (size < expected)
  {
    error = "truncated binary STL: the header announces " + std::to_string(count) + " triangles (" +
            std::to_string(expected) + " bytes) but the file has " + std::to_string(size) +
            " bytes";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
// Unpacks a gzip file into a temporary file; returns its path or "".
std::string Gunzip(const std::string& path, const std::string& suffix, std::string& error)
{
  gzFile in = gzopen(path.c_str(), "rb");
  if (!in)
  {
    error = "cannot open gzip file";
    return "";
  }
  std::string pattern = "/tmp/surface-remesh-XXXXXX" + suffix;
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = mkstemps(name.data(), static_cast<int>(suffix.size()));
  if (fd < 0)
  {
    gzclose(in);
    error = std::string("cannot create a temporary file: ") + std::strerror(errno);
    return "";
  }
  FILE* out = fdopen(fd, "wb");
  std::vector<char> buffer(1 << 16);
  int read = 0;
  long total = 0;
  while ((read = gzread(in, buffer.data(), static_cast<unsigned>(buffer.size()))) > 0)
  {
    std::fwrite(buffer.data(), 1, static_cast<std::size_t>(read), out);
    total += read;
  }
  int code = Z_OK;
  const char* text = gzerror(in, &code);
  const std::string message = text ? text : "?"; // gzclose frees the text
  const int closed = gzclose(in);
  std::fclose(out);
  if (read < 0 || (code != Z_OK && code != Z_STREAM_END) || closed != Z_OK)
  {
    std::remove(name.data());
    error = "corrupt or truncated gzip data (" +
            (code != Z_OK ? message : std::string("bad checksum or end of data")) + ")";
    return "";
  }
  if (total == 0)
  {
    std::remove(name.data());
    error = "the gzip file unpacks to nothing";
    return "";
  }
  return std::string(name.data());
}

//------------------------------------------------------------------------------
bool IsNonFiniteWord(std::string word)
{
  word = Lower(word);
  if (!word.empty() && (word[0] == '+' || word[0] == '-'))
  {
    word = word.substr(1);
  }
  return word == "nan" || word == "inf" || word == "infinity" || word.rfind("nan(", 0) == 0;
}

//------------------------------------------------------------------------------
// Text formats: VTK's OBJ reader reads "nan" as 0 and the legacy reader stops
// at it, so count the points with a NaN or infinite coordinate before reading:
// OBJ "v" lines, the lines after a PLY header, the triples after "POINTS n".
long CountNonFinitePoints(const std::string& path, const std::string& format)
{
  std::ifstream file(path, std::ios::binary);
  long count = 0;
  if (format == "vtk")
  {
    std::string word;
    while (file >> word && word != "POINTS")
    {
    }
    long n = 0;
    std::string type;
    if (!(file >> n >> type))
    {
      return 0;
    }
    for (long i = 0; i < n; ++i)
    {
      bool bad = false;
      for (int k = 0; k < 3 && file >> word; ++k)
      {
        bad = bad || IsNonFiniteWord(word);
      }
      count += bad ? 1 : 0;
    }
    return count;
  }
  std::string line;
  bool body = format != "ply";
  while (std::getline(file, line))
  {
    if (!body)
    {
      body = line.rfind("end_header", 0) == 0;
      continue;
    }
    if (format != "ply" && line.rfind("v ", 0) != 0 && line.rfind("v\t", 0) != 0)
    {
      continue;
    }
    std::istringstream words(line);
    std::string word;
    bool bad = false;
    while (words >> word)
    {
      bad = bad || IsNonFiniteWord(word);
    }
    count += bad ? 1 : 0;
  }
  return count;
}

//------------------------------------------------------------------------------
// Runs `read` with the process's stderr sent to a temporary file and returns
// what was printed there (the PLY code prints its errors with fprintf).
std::string CaptureStderr(const std::function<void()>& read)
{
  std::fflush(stderr);
  char name[] = "/tmp/surface-remesh-stderr-XXXXXX";
  const int fd = mkstemp(name);
  if (fd < 0)
  {
    read();
    return "";
  }
  const int saved = dup(2);
  dup2(fd, 2);
  read();
  std::fflush(stderr);
  dup2(saved, 2);
  close(saved);
  close(fd);
  std::ifstream file(name);
  std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  std::remove(name);
  return text;
}

//------------------------------------------------------------------------------
// True if the file's header says it is text (ASCII PLY, ASCII legacy VTK).
bool IsTextHeader(const std::string& path, const char* marker)
{
  std::ifstream file(path, std::ios::binary);
  std::string head(1024, '\0');
  file.read(&head[0], static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(file.gcount()));
  return head.find(marker) != std::string::npos;
}

//------------------------------------------------------------------------------
// Some VTK readers crash on corrupt files (vtkPLYReader, vtkPolyDataReader on
// garbage counts). Try the read in a child process first: if the child dies,
// the file is reported as corrupt instead of taking the tool down.
bool SurvivesRead(const std::function<void()>& read, const std::string& what, std::string& error)
{
  std::fflush(nullptr);
  const pid_t child = fork();
  if (child < 0)
  {
    return true; // no sandbox available: read directly
  }
  if (child == 0)
  {
    alarm(600);
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 2);
    read();
    _exit(0);
  }
  int status = 0;
  while (waitpid(child, &status, 0) < 0 && errno == EINTR)
  {
  }
  if (WIFSIGNALED(status))
  {
    const int signal = WTERMSIG(status);
    error = signal == SIGALRM
              ? "the " + what + " reader did not finish within 600 s (corrupt file?)"
              : "the " + what + " reader crashed on this file (signal " + std::to_string(signal) +
                  "): it is corrupt or truncated";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
std::string FirstOr(const std::vector<std::string>& messages, const std::string& fallback)
{
  return messages.empty() ? fallback : messages.front();
}
} // namespace

namespace surface_remesh
{
//------------------------------------------------------------------------------
std::string FormatOf(const std::string& path)
{
  const std::string lower = Lower(path);
  for (const char* format : { "obj.gz", "stl", "obj", "ply", "vtp", "vtk" })
  {
    if (EndsWith(lower, std::string(".") + format))
    {
      return format;
    }
  }
  return "";
}

//------------------------------------------------------------------------------
bool CanRead(const std::string& format)
{
  return !format.empty();
}

//------------------------------------------------------------------------------
bool CanWrite(const std::string& format)
{
  return !format.empty() && format != "obj.gz";
}

//------------------------------------------------------------------------------
void CaptureVTKMessages()
{
  if (!Window)
  {
    Window = CaptureWindow::New();
    vtkOutputWindow::SetInstance(Window);
    // VTK also logs errors to stderr through loguru: the tool says them once.
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  }
}

//------------------------------------------------------------------------------
Messages TakeVTKMessages()
{
  Messages messages;
  if (Window)
  {
    std::swap(messages, Window->Captured);
  }
  return messages;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkDataSet> ReadDataSet(const std::string& path, std::string& error)
{
  const std::string lower = Lower(path);
  const bool xml = EndsWith(lower, ".vtu") || EndsWith(lower, ".vti") || EndsWith(lower, ".vts") ||
                   EndsWith(lower, ".vtr");
  if (!xml && FormatOf(path) != "vtk")
  {
    return ReadSurface(path, error);
  }
  if (!std::ifstream(path, std::ios::binary))
  {
    error = "cannot open '" + path + "': " + std::strerror(errno);
    return nullptr;
  }
  vtkSmartPointer<vtkAlgorithm> reader;
  if (xml)
  {
    auto generic = vtkSmartPointer<vtkXMLGenericDataObjectReader>::New();
    generic->SetFileName(path.c_str());
    reader = generic;
  }
  else
  {
    auto legacy = vtkSmartPointer<vtkDataSetReader>::New();
    legacy->SetFileName(path.c_str());
    reader = legacy;
  }
  CaptureVTKMessages();
  TakeVTKMessages();
  reader->Update();
  const Messages messages = TakeVTKMessages();
  vtkDataSet* data = vtkDataSet::SafeDownCast(reader->GetOutputDataObject(0));
  if (!data || data->GetNumberOfPoints() == 0)
  {
    error = "'" + path + "' holds no dataset with points" +
            (messages.Errors.empty() ? std::string() : ": " + messages.Errors.front());
    return nullptr;
  }
  vtkSmartPointer<vtkDataSet> result;
  result.TakeReference(data->NewInstance());
  result->ShallowCopy(data);
  return result;
}

vtkSmartPointer<vtkPolyData> ReadSurface(const std::string& path, std::string& error)
{
  CaptureVTKMessages();
  TakeVTKMessages();
  const std::string format = FormatOf(path);
  if (format.empty())
  {
    error = "'" + path + "': unsupported file extension (read: .stl .obj .obj.gz .ply .vtp .vtk)";
    return nullptr;
  }
  std::ifstream probe(path, std::ios::binary | std::ios::ate);
  if (!probe)
  {
    error = "cannot open '" + path + "': " + std::strerror(errno);
    return nullptr;
  }
  const long size = static_cast<long>(probe.tellg());
  probe.close();
  if (size <= 0)
  {
    error = "'" + path + "' is an empty file";
    return nullptr;
  }

  std::string file = path;
  std::string temporary;
  vtkSmartPointer<vtkAlgorithm> reader;
  if (format == "stl")
  {
    if (!CheckStl(path, size, error))
    {
      error = "'" + path + "': " + error;
      return nullptr;
    }
    auto stl = vtkSmartPointer<vtkSTLReader>::New();
    stl->SetFileName(file.c_str());
    stl->MergingOff();   // the filter merges (and counts what it merged)
    stl->ScalarTagsOn(); // ASCII solids -> STLSolidLabeling, usable as region array
    reader = stl;
  }
  else if (format == "obj" || format == "obj.gz")
  {
    if (format == "obj.gz")
    {
      temporary = Gunzip(path, ".obj", error);
      if (temporary.empty())
      {
        error = "'" + path + "': " + error;
        return nullptr;
      }
      file = temporary;
    }
    auto obj = vtkSmartPointer<vtkOBJReader>::New();
    obj->SetFileName(file.c_str());
    reader = obj;
  }
  else if (format == "ply")
  {
    if (!vtkPLYReader::CanReadFile(path.c_str()))
    {
      error =
        "'" + path + "': not a valid PLY file (no 'ply' header with vertex and face elements)";
      return nullptr;
    }
    auto ply = vtkSmartPointer<vtkPLYReader>::New();
    ply->SetFileName(file.c_str());
    reader = ply;
  }
  else if (format == "vtp")
  {
    auto vtp = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    if (!vtp->CanReadFile(path.c_str()))
    {
      error = "'" + path + "': not a VTK XML PolyData (.vtp) file";
      return nullptr;
    }
    vtp->SetFileName(file.c_str());
    reader = vtp;
  }
  else
  {
    auto legacy = vtkSmartPointer<vtkPolyDataReader>::New();
    legacy->SetFileName(file.c_str());
    if (!legacy->IsFilePolyData())
    {
      error = "'" + path + "': not a legacy VTK file holding POLYDATA";
      return nullptr;
    }
    reader = legacy;
  }
  const bool text = format == "obj" || format == "obj.gz" ||
                    (format == "ply" && IsTextHeader(file, "format ascii")) ||
                    (format == "vtk" && IsTextHeader(file, "ASCII"));
  if (text)
  {
    const long nonFinite = CountNonFinitePoints(file, format == "obj.gz" ? "obj" : format);
    if (nonFinite > 0)
    {
      if (!temporary.empty())
      {
        std::remove(temporary.c_str());
      }
      error = "'" + path + "': " + std::to_string(nonFinite) +
              " point(s) with NaN or infinite coordinates; coordinates must be finite";
      return nullptr;
    }
  }
  if ((format == "ply" || format == "vtk" || format == "obj" || format == "obj.gz") &&
      !SurvivesRead([&]() { reader->Update(); }, format, error))
  {
    if (!temporary.empty())
    {
      std::remove(temporary.c_str());
    }
    error = "'" + path + "': " + error;
    return nullptr;
  }
  const std::string printed = CaptureStderr([&]() { reader->Update(); });
  if (!temporary.empty())
  {
    std::remove(temporary.c_str());
  }
  Messages messages = TakeVTKMessages();
  if (!printed.empty())
  {
    // Raw reader output: the end of the data before the end of the elements
    // is an error (a truncated file), anything else a warning.
    const std::string first = CleanMessage(printed.substr(0, printed.find('\n')));
    if (printed.find("end of file") != std::string::npos)
    {
      messages.Errors.insert(messages.Errors.begin(), "truncated file (" + first + ")");
    }
    else
    {
      messages.Warnings.push_back(first);
    }
  }
  vtkPolyData* output = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!messages.Errors.empty())
  {
    error = "'" + path + "': cannot read it as " + format + ": " + messages.Errors.front();
    return nullptr;
  }
  if (!output || output->GetNumberOfPoints() == 0)
  {
    error = "'" + path + "': no points could be read (empty, truncated or not a valid " + format +
            " file" + (messages.Warnings.empty() ? "" : ": " + FirstOr(messages.Warnings, "")) +
            ")";
    return nullptr;
  }
  if (output->GetNumberOfCells() == 0)
  {
    error = "'" + path + "': " + std::to_string(output->GetNumberOfPoints()) +
            " points but no cells were read (truncated, or a point cloud without faces)";
    return nullptr;
  }
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->ShallowCopy(output);
  return result;
}

//------------------------------------------------------------------------------
bool WriteSurface(const std::string& path, vtkPolyData* data, std::string& error)
{
  CaptureVTKMessages();
  TakeVTKMessages();
  const std::string format = FormatOf(path);
  if (!CanWrite(format))
  {
    error = "'" + path + "': unsupported output extension (write: .vtp .vtk .stl .ply .obj)";
    return false;
  }
  int ok = 0;
  if (format == "vtp")
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(path.c_str());
    writer->SetInputData(data);
    writer->SetDataModeToAppended();
    writer->SetCompressorTypeToZLib();
    ok = writer->Write();
  }
  else if (format == "vtk")
  {
    vtkNew<vtkPolyDataWriter> writer;
    writer->SetFileName(path.c_str());
    writer->SetInputData(data);
    writer->SetFileTypeToBinary();
    ok = writer->Write();
  }
  else if (format == "stl")
  {
    vtkNew<vtkSTLWriter> writer;
    writer->SetFileName(path.c_str());
    writer->SetInputData(data);
    writer->SetFileTypeToBinary();
    ok = writer->Write();
  }
  else if (format == "ply")
  {
    vtkNew<vtkPLYWriter> writer;
    writer->SetFileName(path.c_str());
    writer->SetInputData(data);
    writer->SetFileTypeToBinary();
    ok = writer->Write();
  }
  else
  {
    vtkNew<vtkOBJWriter> writer;
    writer->SetFileName(path.c_str());
    writer->SetInputData(data);
    ok = writer->Write();
  }
  const Messages messages = TakeVTKMessages();
  if (!ok || !messages.Errors.empty())
  {
    error = "cannot write '" + path + "': " + FirstOr(messages.Errors, std::strerror(errno));
    return false;
  }
  return true;
}
}
