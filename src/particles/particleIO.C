#include "particleIO.H"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <new>
#include <ostream>
#include <system_error>
#include <type_traits>

#include <unistd.h>

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include "atomicFile.H"
#include "error.H"
#include "timeFolders.H"

namespace swf {

namespace fs = std::filesystem;

namespace {

// Collects VTK's error messages instead of letting them go to the terminal, so that
// they end up in the FatalError.
class ErrorCatcher
{
public:
    explicit ErrorCatcher(vtkObject* object)
    {
        callback_->SetClientData(&messages_);
        callback_->SetCallback([](vtkObject*, unsigned long, void* clientData, void* callData) {
            auto* messages = static_cast<std::string*>(clientData);
            const char* text = static_cast<const char*>(callData);
            if (!messages->empty()) *messages += "; ";
            *messages += text ? text : "unknown VTK error";
            while (!messages->empty() && (messages->back() == '\n' || messages->back() == ' ')) messages->pop_back();
        });
        object->AddObserver(vtkCommand::ErrorEvent, callback_);
        object->AddObserver(vtkCommand::WarningEvent, callback_);
    }
    bool any() const { return !messages_.empty(); }
    const std::string& messages() const { return messages_; }

private:
    vtkNew<vtkCallbackCommand> callback_;
    std::string messages_;
};

// A VTK array over the particles' own values, without a copy (VTK neither changes nor
// frees them: the writer only reads): a write of a million particles then needs only
// the points and the velocity vectors as extra memory.
template<class ArrayT, class T>
vtkNew<ArrayT> viewArray(const char* name, const std::vector<T>& values)
{
    static_assert(sizeof(typename ArrayT::ValueType) == sizeof(T));
    vtkNew<ArrayT> a;
    a->SetName(name);
    a->SetNumberOfComponents(1);
    if (!values.empty())
        a->SetArray(reinterpret_cast<typename ArrayT::ValueType*>(const_cast<T*>(values.data())),
                    vtkIdType(values.size()), 1);
    return a;
}

vtkNew<vtkDoubleArray> makeScalar(const char* name, double value)
{
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->SetNumberOfComponents(1);
    a->SetNumberOfTuples(1);
    a->SetValue(0, value);
    return a;
}

// VTK type ids that hold a T exactly (int64 has several names).
template<class T> bool holds(int vtkType)
{
    if constexpr (std::is_same_v<T, double>) return vtkType == VTK_DOUBLE;
    else if constexpr (std::is_same_v<T, std::int64_t>)
        return vtkType == VTK_LONG_LONG || (vtkType == VTK_LONG && sizeof(long) == 8)
            || (vtkType == VTK_ID_TYPE && sizeof(vtkIdType) == 8);
    else if constexpr (std::is_same_v<T, std::uint8_t>) return vtkType == VTK_UNSIGNED_CHAR;
    else if constexpr (std::is_same_v<T, std::int32_t>) return vtkType == VTK_INT;
    else return false;
}

template<class T> const char* typeName()
{
    if constexpr (std::is_same_v<T, double>) return "Float64";
    else if constexpr (std::is_same_v<T, std::int64_t>) return "Int64";
    else if constexpr (std::is_same_v<T, std::uint8_t>) return "UInt8";
    else return "Int32";
}

// The array `name` of `data`, checked for type, components and length.
template<class T>
vtkDataArray* checkedArray(const fs::path& file, vtkFieldData* data, const char* kind, const char* name,
                           int components, vtkIdType tuples)
{
    vtkAbstractArray* abstract = data ? data->GetAbstractArray(name) : nullptr;
    if (!abstract) fatal(file.string() + ": missing " + kind + " array '" + name + "'");
    vtkDataArray* a = vtkDataArray::SafeDownCast(abstract);
    if (!a || !holds<T>(a->GetDataType()) || a->GetNumberOfComponents() != components)
        fatal(file.string() + ": " + kind + " array '" + name + "' is not " + typeName<T>() + " with "
              + std::to_string(components) + " component(s)");
    if (a->GetNumberOfTuples() != tuples)
        fatal(file.string() + ": " + kind + " array '" + name + "' has " + std::to_string(a->GetNumberOfTuples())
              + " values, expected " + std::to_string(tuples));
    return a;
}

template<class T>
void readPointArray(const fs::path& file, vtkPointData* pd, const char* name, std::vector<T>& out, std::size_t n)
{
    vtkDataArray* a = checkedArray<T>(file, pd, "point", name, 1, vtkIdType(n));
    out.resize(n);
    if (n) std::memcpy(out.data(), a->GetVoidPointer(0), n * sizeof(T));
}

double readScalar(const fs::path& file, vtkFieldData* fd, const char* name)
{
    return checkedArray<double>(file, fd, "field", name, 1, 1)->GetTuple1(0);
}

std::string pidSuffix() { return std::to_string(long(::getpid())); }

// A count read from a damaged file may not fit any integer type: spelt from the double.
std::string countText(double v)
{
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
}

// VTK's XML reader believes the sizes a file states and allocates them before it finds
// the data missing: one damaged byte can make it ask for many gigabytes. So the counts of
// the XML part and the block headers of the appended data are checked against the
// file's size first. zlib cannot compress more than 1032:1, so no real file states more.
class StatedSizes
{
public:
    StatedSizes(const fs::path& file, std::uintmax_t size) : file_(file), size_(size), in_(file, std::ios::binary)
    {
        if (!in_) fatal("cannot open '" + file.string() + "'");
        // The XML part: up to the raw appended data, at most 1 MB (ours is a few kB).
        std::string xml(std::size_t(std::min<std::uintmax_t>(size, 1 << 20)), '\0');
        in_.read(xml.data(), std::streamsize(xml.size()));
        xml.resize(std::size_t(in_.gcount()));
        const std::size_t appended = xml.find("<AppendedData");
        if (appended != std::string::npos)
        {
            // As VTK finds it: after the tag's '>' and white space, one character ('_') on.
            std::size_t k = xml.find('>', appended);
            if (k != std::string::npos)
                while (++k < xml.size() && std::isspace(static_cast<unsigned char>(xml[k]))) {}
            dataStart_ = k >= xml.size() ? std::size_t(size) : k + 1;
            const std::size_t tagEnd = xml.find('>', appended);
            base64_ = xml.substr(appended, tagEnd == std::string::npos ? std::string::npos : tagEnd - appended)
                          .find("encoding=\"base64\"") != std::string::npos;
            xml.resize(appended);
        }
        xml_ = std::move(xml);
    }

    void check()
    {
        // VTK 9.1 dereferences a null array for a type it does not know, so only its own
        // type names pass; entities (never written here) could spell any name.
        if (xml_.find('&') != std::string::npos) damaged("the XML part has an entity reference");
        // A comment or CDATA section could hide or fake the elements looked at here.
        if (xml_.find("<!") != std::string::npos) damaged("the XML part has a comment or CDATA section");
        static const std::vector<std::string> types = {"PolyData", "Int8", "UInt8", "Int16", "UInt16", "Int32",
                                                       "UInt32", "Int64", "UInt64", "Float32", "Float64", "String"};
        for (const std::string& type : attributes("type"))
            if (std::find(types.begin(), types.end(), type) == types.end())
                damaged("unknown type \"" + type.substr(0, 40) + "\"");
        elements();
        // ... and an array with no type at all (VTK makes no array for it either).
        for (const std::string element : {"<DataArray", "<Array"})
            for (std::size_t at = xml_.find(element); at != std::string::npos; at = xml_.find(element, at + 1))
            {
                const std::string tag = xml_.substr(at, xml_.find('>', at) - at);
                if (attributes(tag, "type").size() != 1) damaged("an array has no type or more than one");
            }
        const double most = 1100.0 * double(size_) + 4096;   // bytes of data the file could hold
        for (const char* count : {"NumberOfPoints", "NumberOfVerts", "NumberOfLines", "NumberOfStrips",
                                  "NumberOfPolys", "NumberOfTuples", "NumberOfComponents"})
            for (const double n : values(count))
                // Components multiply the tuples VTK allocates: tensors have 9, ours 3 at most.
                if (!(n >= 0 && n <= (std::string(count) == "NumberOfComponents" ? 64 : most)))
                    damaged(std::string("it states ") + count + "=\"" + countText(n) + "\"");
        if (dataStart_ == 0) return;
        // Base64-encoded appended data (VTK's default outside this suite) carries its block
        // headers encoded too: VTK decodes them into what the XML's counts allow, so only
        // the raw headers are checked here.
        if (base64_) return;
        const bool compressed = xml_.find("compressor=") != std::string::npos;
        const int width = xml_.find("header_type=\"UInt64\"") != std::string::npos ? 8 : 4;
        swap_ = (xml_.find("byte_order=\"BigEndian\"") != std::string::npos) == (std::endian::native == std::endian::little);
        for (const double offset : values("offset"))
        {
            const double at = double(dataStart_) + offset;
            if (!(offset >= 0 && at <= double(size_))) damaged("an array's offset is outside the file");
            in_.clear();
            in_.seekg(std::streamoff(at));
            if (!compressed)
            {
                if (double(header(width)) > double(size_) - at) damaged("an array is longer than the file");
                continue;
            }
            const std::uint64_t blocks = header(width), blockSize = header(width), lastSize = header(width);
            // VTK divides by the block size when there are blocks (an empty array has none
            // and VTK writes its block size as 0).
            if ((blocks > 0 && blockSize == 0) || lastSize > blockSize)
                damaged("an array states a block size of 0 or below its last block's");
            if (double(blocks) * width > double(size_) - at) damaged("an array states more blocks than the file holds");
            double stored = 0;
            for (std::uint64_t b = 0; b < blocks; ++b) stored += double(header(width));
            if (stored > double(size_) - at) damaged("an array's compressed blocks are longer than the file");
            const double unpacked = blocks == 0 ? 0 : double(blocks - 1) * double(blockSize) + double(lastSize ? lastSize : blockSize);
            if (double(blockSize) > most || unpacked > 1100.0 * stored + 4096)
                damaged("an array states " + countText(unpacked) + " bytes from " + countText(stored)
                        + " compressed ones");
        }
    }

private:
    const fs::path& file_;
    std::uintmax_t size_;
    std::ifstream in_;
    std::string xml_;
    std::size_t dataStart_ = 0;
    bool base64_ = false;
    bool swap_ = false;

    [[noreturn]] void damaged(const std::string& why) const
    {
        fatal("cannot read '" + file_.string() + "': the file is damaged or truncated (" + why + ", in a file of "
              + std::to_string(size_) + " bytes)");
    }

    // VTK takes every child of FieldData, PointData, Points, Verts... for an array, and
    // crashes on one that is not: only the elements of a PolyData file, in their places.
    void elements() const
    {
        static const std::vector<std::string> known = {
            "VTKFile", "PolyData", "FieldData", "Piece", "PointData", "CellData", "Points", "Verts", "Lines",
            "Strips", "Polys", "DataArray", "Array", "InformationKey", "Value", "AppendedData"};
        static const std::vector<std::string> holdArrays = {"FieldData", "PointData", "CellData", "Points",
                                                            "Verts", "Lines", "Strips", "Polys"};
        std::vector<std::string> open;
        for (std::size_t at = xml_.find('<'); at != std::string::npos; at = xml_.find('<', at + 1))
        {
            if (at + 1 < xml_.size() && xml_[at + 1] == '?') continue;
            const bool closing = at + 1 < xml_.size() && xml_[at + 1] == '/';
            std::size_t end = at + (closing ? 2 : 1);
            while (end < xml_.size() && std::isalnum(static_cast<unsigned char>(xml_[end]))) ++end;
            const std::string name = xml_.substr(at + (closing ? 2 : 1), end - at - (closing ? 2 : 1));
            if (closing)
            {
                if (!open.empty() && open.back() == name) open.pop_back();
                continue;
            }
            if (std::find(known.begin(), known.end(), name) == known.end())
                damaged("unknown element <" + name.substr(0, 40) + ">");
            if (!open.empty() && std::find(holdArrays.begin(), holdArrays.end(), open.back()) != holdArrays.end()
                && name != "DataArray" && name != "Array")
                damaged("<" + name + "> inside <" + open.back() + ">");
            const std::size_t close = xml_.find('>', end);
            if (close == std::string::npos || xml_[close - 1] != '/') open.push_back(name);
        }
    }

    // Every value of attribute `name` in `text` (name = "value" or 'value', after white space).
    static std::vector<std::string> attributes(const std::string& text, const std::string& name)
    {
        std::vector<std::string> out;
        for (std::size_t at = text.find(name); at != std::string::npos; at = text.find(name, at + 1))
        {
            if (at == 0 || !std::isspace(static_cast<unsigned char>(text[at - 1]))) continue;
            std::size_t k = at + name.size();
            while (k < text.size() && std::isspace(static_cast<unsigned char>(text[k]))) ++k;
            if (k >= text.size() || text[k] != '=') continue;
            ++k;
            while (k < text.size() && std::isspace(static_cast<unsigned char>(text[k]))) ++k;
            if (k >= text.size() || (text[k] != '"' && text[k] != '\'')) continue;
            const std::size_t close = text.find(text[k], k + 1);
            if (close == std::string::npos) continue;
            out.push_back(text.substr(k + 1, close - k - 1));
        }
        return out;
    }
    std::vector<std::string> attributes(const std::string& name) const { return attributes(xml_, name); }

    // Every value of attribute `name` that reads as a number.
    std::vector<double> values(const std::string& name) const
    {
        std::vector<double> out;
        for (const std::string& text : attributes(name))
        {
            char* end = nullptr;
            const double v = std::strtod(text.c_str(), &end);
            if (end != text.c_str()) out.push_back(v);
        }
        return out;
    }

    std::uint64_t header(int width)
    {
        unsigned char b[8] = {};
        if (!in_.read(reinterpret_cast<char*>(b), width)) damaged("a block header is cut off");
        std::uint64_t v = 0;
        for (int k = 0; k < width; ++k)
            v |= std::uint64_t(b[swap_ ? width - 1 - k : k]) << (8 * k);
        return v;
    }
};

} // namespace

void writeParticlesVtp(const fs::path& file, const ParticleSet& ps, double time)
{
    const std::size_t n = ps.size();
    const vtkIdType nn = vtkIdType(n);

    vtkNew<vtkPolyData> poly;

    vtkNew<vtkDoubleArray> xyz;
    xyz->SetNumberOfComponents(3);
    xyz->SetNumberOfTuples(nn);
    double* pxyz = xyz->GetPointer(0);
    for (std::size_t i = 0; i < n; ++i)
    {
        pxyz[3 * i] = ps.x[i];
        pxyz[3 * i + 1] = 0;
        pxyz[3 * i + 2] = ps.z[i];
    }
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetData(xyz);
    poly->SetPoints(points);

    // One vertex cell per point, so that ParaView draws them with any representation.
    // 32-bit connectivity (and offsets) where it fits: half the memory of vtkIdType.
    const auto identity = [nn](auto array) -> vtkSmartPointer<vtkDataArray> {
        using Value = typename std::remove_reference_t<decltype(*array)>::ValueType;
        array->SetNumberOfTuples(nn);
        for (vtkIdType i = 0; i < nn; ++i) array->SetValue(i, Value(i));
        return array;
    };
    const vtkSmartPointer<vtkDataArray> connectivity =
        n < std::size_t(std::numeric_limits<std::int32_t>::max()) ? identity(vtkSmartPointer<vtkTypeInt32Array>::New())
                                                                  : identity(vtkSmartPointer<vtkIdTypeArray>::New());
    vtkNew<vtkCellArray> verts;
    verts->SetData(1, connectivity);
    poly->SetVerts(verts);

    vtkNew<vtkDoubleArray> velocity;
    velocity->SetName("velocity");
    velocity->SetNumberOfComponents(3);
    velocity->SetNumberOfTuples(nn);
    double* pv = velocity->GetPointer(0);
    for (std::size_t i = 0; i < n; ++i)
    {
        pv[3 * i] = ps.u[i];
        pv[3 * i + 1] = 0;
        pv[3 * i + 2] = ps.w[i];
    }
    vtkPointData* pd = poly->GetPointData();
    pd->AddArray(velocity);
    pd->AddArray(viewArray<vtkDoubleArray>("rho", ps.rho));
    pd->AddArray(viewArray<vtkDoubleArray>("p", ps.p));
    pd->AddArray(viewArray<vtkDoubleArray>("mass", ps.mass));
    pd->AddArray(viewArray<vtkDoubleArray>("x0", ps.x0));
    pd->AddArray(viewArray<vtkDoubleArray>("z0", ps.z0));
    pd->AddArray(viewArray<vtkTypeInt64Array>("id", ps.id));
    pd->AddArray(viewArray<vtkUnsignedCharArray>("type", ps.type));
    pd->AddArray(viewArray<vtkIntArray>("bodyId", ps.bodyId));
    if (ps.holdsContinuityCorrectionMean)
        pd->AddArray(viewArray<vtkDoubleArray>("continuityCorrectionMean", ps.continuityCorrectionMean));

    vtkFieldData* fd = poly->GetFieldData();
    fd->AddArray(makeScalar("time", time));
    fd->AddArray(makeScalar("dx", ps.dx));
    vtkNew<vtkStringArray> names;
    names->SetName("bodyNames");
    names->SetNumberOfValues(vtkIdType(ps.bodyNames.size()));
    for (std::size_t b = 0; b < ps.bodyNames.size(); ++b) names->SetValue(vtkIdType(b), ps.bodyNames[b]);
    fd->AddArray(names);

    // Written next to the target and renamed: readers never see a half file.
    const fs::path tmp = (file.has_parent_path() ? file.parent_path() : fs::path("."))
                       / (file.filename().string() + ".tmp." + pidSuffix());
    vtkNew<vtkXMLPolyDataWriter> writer;
    ErrorCatcher errors(writer);
    writer->SetFileName(tmp.c_str());
    writer->SetInputData(poly);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToZLib();
    writer->SetHeaderTypeToUInt64();
    const int ok = writer->Write();

    std::error_code ec;
    if (ok != 1 || writer->GetErrorCode() != 0 || errors.any())
    {
        fs::remove(tmp, ec);
        fatal("cannot write '" + file.string() + "'" + (errors.any() ? ": " + errors.messages() : std::string()));
    }
    fs::rename(tmp, file, ec);
    if (ec)
    {
        const std::string why = ec.message();
        fs::remove(tmp, ec);
        fatal("cannot write '" + file.string() + "': renaming '" + tmp.string() + "' failed: " + why);
    }
}

namespace {

ParticleSet readVtp(const fs::path& file, double* time)
{
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) fatal("cannot find " + file.string());
    const std::uintmax_t size = fs::file_size(file, ec);
    if (ec) fatal("cannot read '" + file.string() + "': " + ec.message());
    StatedSizes(file, size).check();

    vtkNew<vtkXMLPolyDataReader> reader;
    ErrorCatcher errors(reader);
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkPolyData* poly = reader->GetOutput();
    if (errors.any() || reader->GetErrorCode() != 0 || !poly)
        fatal("cannot read '" + file.string() + "'" + (errors.any() ? ": " + errors.messages() : std::string()));

    const vtkIdType nn = poly->GetNumberOfPoints();
    const std::size_t n = std::size_t(nn);
    ParticleSet ps;
    ps.resize(n);

    if (nn > 0)
    {
        vtkDataArray* xyz = poly->GetPoints() ? poly->GetPoints()->GetData() : nullptr;
        if (!xyz || xyz->GetDataType() != VTK_DOUBLE || xyz->GetNumberOfComponents() != 3)
            fatal(file.string() + ": points are not Float64 with 3 components");
        const double* pxyz = static_cast<const double*>(xyz->GetVoidPointer(0));
        for (std::size_t i = 0; i < n; ++i)
        {
            ps.x[i] = pxyz[3 * i];
            ps.z[i] = pxyz[3 * i + 2];
        }
    }

    vtkPointData* pd = poly->GetPointData();
    vtkDataArray* velocity = checkedArray<double>(file, pd, "point", "velocity", 3, nn);
    if (nn > 0)
    {
        const double* pv = static_cast<const double*>(velocity->GetVoidPointer(0));
        for (std::size_t i = 0; i < n; ++i)
        {
            ps.u[i] = pv[3 * i];
            ps.w[i] = pv[3 * i + 2];
        }
    }
    readPointArray(file, pd, "rho", ps.rho, n);
    readPointArray(file, pd, "p", ps.p, n);
    readPointArray(file, pd, "mass", ps.mass, n);
    readPointArray(file, pd, "x0", ps.x0, n);
    readPointArray(file, pd, "z0", ps.z0, n);
    readPointArray(file, pd, "id", ps.id, n);
    readPointArray(file, pd, "type", ps.type, n);
    readPointArray(file, pd, "bodyId", ps.bodyId, n);
    // The high-pass continuity correction's state, where the run that wrote it had one.
    if (pd && pd->GetArray("continuityCorrectionMean"))
    {
        ps.holdContinuityCorrectionMean();
        readPointArray(file, pd, "continuityCorrectionMean", ps.continuityCorrectionMean, n);
    }

    vtkFieldData* fd = poly->GetFieldData();
    const double t = readScalar(file, fd, "time");
    if (time) *time = t;
    ps.dx = readScalar(file, fd, "dx");

    vtkAbstractArray* namesArray = fd ? fd->GetAbstractArray("bodyNames") : nullptr;
    vtkStringArray* names = vtkStringArray::SafeDownCast(namesArray);
    if (namesArray && !names) fatal(file.string() + ": field array 'bodyNames' is not a string array");
    // An empty string array may be dropped by the XML reader: absent means no bodies.
    if (names)
        for (vtkIdType b = 0; b < names->GetNumberOfValues(); ++b) ps.bodyNames.push_back(names->GetValue(b));

    return ps;
}

} // namespace

ParticleSet readParticlesVtp(const fs::path& file, double* time)
{
    // Only FatalError leaves: VTK and the arrays may run out of memory on a damaged file.
    try
    {
        return readVtp(file, time);
    }
    catch (const FatalError&)
    {
        throw;
    }
    catch (const std::bad_alloc&)
    {
        fatal("cannot read '" + file.string() + "': out of memory (is the file damaged?)");
    }
    catch (const std::exception& e)
    {
        fatal("cannot read '" + file.string() + "': " + e.what());
    }
}

void writeParticleTime(const fs::path& caseDir, const std::string& timeName, double time,
                       const ParticleSet& particles,
                       const std::function<void(const fs::path& tmpFolder)>& extra)
{
    const fs::path target = caseDir / timeName;
    const fs::path tmp = caseDir / (timeName + temporarySuffix());   // .tmp.<pid>: see removeStaleTemporaries
    std::error_code ec;
    fs::remove_all(tmp, ec);   // left over from a crash
    fs::create_directories(tmp, ec);
    if (ec) fatal("cannot create '" + tmp.string() + "': " + ec.message());

    try
    {
        writeParticlesVtp(tmp / "particles.vtp", particles, time);
        if (extra) extra(tmp);
        renameFolderAtomically(tmp, target);
    }
    catch (...)
    {
        fs::remove_all(tmp, ec);
        throw;
    }
    updatePvd(caseDir);
}

ParticleSet readParticleTime(const fs::path& caseDir, const std::string& timeName, double* time)
{
    if (const fs::path pvtp = parallelParticleFile(caseDir, timeName); !pvtp.empty())
        return readParticlePieces(pvtp, 0, 1, time);
    return readParticlesVtp(caseDir / timeName / "particles.vtp", time);
}

fs::path parallelParticleFile(const fs::path& caseDir, const std::string& timeName)
{
    std::error_code ec;
    const fs::path pvtp = caseDir / timeName / "particles.pvtp";
    return fs::is_regular_file(pvtp, ec) ? pvtp : fs::path();
}

bool hasParticles(const fs::path& caseDir, const std::string& timeName)
{
    std::error_code ec;
    return fs::is_regular_file(caseDir / timeName / "particles.vtp", ec) || !parallelParticleFile(caseDir, timeName).empty();
}

std::string pieceName(int r) { return "particles_" + std::to_string(r) + ".vtp"; }

void writeParticlesPvtp(const fs::path& file, int nPieces, bool continuityCorrectionMean)
{
    // The arrays of writeParticlesVtp, by name and type; the pieces hold the field data.
    writeAtomically(file, [&](std::ostream& os) {
        os << "<?xml version=\"1.0\"?>\n"
           << "<VTKFile type=\"PPolyData\" version=\"1.0\" byte_order=\""
           << (std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian")
           << "\" header_type=\"UInt64\">\n"
           << "  <PPolyData GhostLevel=\"0\">\n"
           << "    <PPointData>\n"
           << "      <PDataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\"/>\n";
        for (const char* name : {"rho", "p", "mass", "x0", "z0"})
            os << "      <PDataArray type=\"Float64\" Name=\"" << name << "\"/>\n";
        os << "      <PDataArray type=\"Int64\" Name=\"id\"/>\n"
           << "      <PDataArray type=\"UInt8\" Name=\"type\"/>\n"
           << "      <PDataArray type=\"Int32\" Name=\"bodyId\"/>\n";
        if (continuityCorrectionMean)
            os << "      <PDataArray type=\"Float64\" Name=\"continuityCorrectionMean\"/>\n";
        os << "    </PPointData>\n"
           << "    <PPoints>\n"
           << "      <PDataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\"/>\n"
           << "    </PPoints>\n";
        for (int r = 0; r < nPieces; ++r) os << "    <Piece Source=\"" << pieceName(r) << "\"/>\n";
        os << "  </PPolyData>\n"
           << "</VTKFile>\n";
    });
}

std::vector<fs::path> pvtpPieces(const fs::path& file)
{
    std::ifstream in(file);
    if (!in) fatal("cannot open '" + file.string() + "'");
    std::vector<fs::path> pieces;
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line))
    {
        ++lineNo;
        const std::size_t at = line.find("<Piece");
        if (at == std::string::npos) continue;
        const std::size_t s = line.find("Source=\"", at);
        const std::size_t e = s == std::string::npos ? s : line.find('"', s + 8);
        if (e == std::string::npos) fatalIn(file.string(), lineNo, "a <Piece> without Source=\"...\"");
        const std::string name = line.substr(s + 8, e - s - 8);
        if (name.empty() || name.find('/') != std::string::npos || name.find("..") != std::string::npos)
            fatalIn(file.string(), lineNo, "piece '" + name + "' is not a file name in the folder of the .pvtp");
        pieces.push_back(file.parent_path() / name);
    }
    if (pieces.empty()) fatal(file.string() + ": names no <Piece Source=\"...\"/> (a damaged parallel write?)");
    std::error_code ec;
    for (const auto& p : pieces)
        if (!fs::is_regular_file(p, ec))
            fatal(file.string() + ": its piece " + p.string() + " is missing (an incomplete parallel write?)");
    return pieces;
}

void appendParticles(ParticleSet& to, const ParticleSet& from)
{
    if (to.bodyNames.empty()) to.bodyNames = from.bodyNames;
    if (!(to.dx > 0)) to.dx = from.dx;
    const auto cat = [](auto& a, const auto& b) { a.insert(a.end(), b.begin(), b.end()); };
    cat(to.x, from.x); cat(to.z, from.z); cat(to.u, from.u); cat(to.w, from.w);
    cat(to.rho, from.rho); cat(to.p, from.p); cat(to.mass, from.mass); cat(to.x0, from.x0); cat(to.z0, from.z0);
    cat(to.id, from.id); cat(to.type, from.type); cat(to.bodyId, from.bodyId);
    if (from.holdsContinuityCorrectionMean)
    {
        to.continuityCorrectionMean.resize(to.x.size() - from.x.size(), 0.0);
        to.holdsContinuityCorrectionMean = true;
        cat(to.continuityCorrectionMean, from.continuityCorrectionMean);
    }
    else if (to.holdsContinuityCorrectionMean) to.continuityCorrectionMean.resize(to.x.size(), 0.0);
}

ParticleSet readParticlePieces(const fs::path& pvtp, int reader, int nReaders, double* time)
{
    const std::vector<fs::path> pieces = pvtpPieces(pvtp);
    ParticleSet all;
    bool first = true;
    for (std::size_t k = 0; k < pieces.size(); ++k)
    {
        if (int(k % std::size_t(nReaders)) != reader) continue;
        double t = 0;
        const ParticleSet piece = readParticlesVtp(pieces[k], &t);
        if (first && time) *time = t;
        if (!first && piece.dx != all.dx)
            fatal(pieces[k].string() + ": dx " + std::to_string(piece.dx) + " differs from the other pieces' " +
                  std::to_string(all.dx));
        first = false;
        appendParticles(all, piece);
    }
    return all;
}

fs::path pvdFile(const fs::path& caseDir)
{
    std::error_code ec;
    fs::path full = fs::weakly_canonical(fs::absolute(caseDir, ec), ec);
    if (full.empty()) full = fs::absolute(caseDir);
    if (full.filename().empty()) full = full.parent_path();
    std::string caseName = full.filename().string();
    if (caseName.empty()) caseName = "case";
    return full / (caseName + ".pvd");
}

void updatePvd(const fs::path& caseDir)
{
    std::error_code ec;

    std::vector<TimeFolder> withParticles;
    for (const TimeFolder& t : listTimes(caseDir))
        if (fs::is_regular_file(caseDir / t.name / "particles.vtp", ec) ||
            fs::is_regular_file(caseDir / t.name / "particles.pvtp", ec))
            withParticles.push_back(t);

    writeAtomically(pvdFile(caseDir), [&](std::ostream& os) {
        os << "<?xml version=\"1.0\"?>\n"
           << "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\""
           << (std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian")
           << "\" header_type=\"UInt64\">\n"
           << "  <Collection>\n";
        // The folder name is the time as written (timeName), and parses as a number.
        for (const TimeFolder& t : withParticles)
            os << "    <DataSet timestep=\"" << t.name << "\" group=\"\" part=\"0\" file=\"" << t.name
               << (parallelParticleFile(caseDir, t.name).empty() ? "/particles.vtp" : "/particles.pvtp") << "\"/>\n";
        os << "  </Collection>\n"
           << "</VTKFile>\n";
    });
}

} // namespace swf
