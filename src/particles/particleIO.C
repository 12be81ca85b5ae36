#include "particleIO.H"

#include <bit>
#include <cstring>
#include <limits>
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

ParticleSet readParticlesVtp(const fs::path& file, double* time)
{
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) fatal("cannot find " + file.string());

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
    return readParticlesVtp(caseDir / timeName / "particles.vtp", time);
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
        if (fs::is_regular_file(caseDir / t.name / "particles.vtp", ec)) withParticles.push_back(t);

    writeAtomically(pvdFile(caseDir), [&](std::ostream& os) {
        os << "<?xml version=\"1.0\"?>\n"
           << "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\""
           << (std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian")
           << "\" header_type=\"UInt64\">\n"
           << "  <Collection>\n";
        // The folder name is the time as written (timeName), and parses as a number.
        for (const TimeFolder& t : withParticles)
            os << "    <DataSet timestep=\"" << t.name << "\" group=\"\" part=\"0\" file=\"" << t.name
               << "/particles.vtp\"/>\n";
        os << "  </Collection>\n"
           << "</VTKFile>\n";
    });
}

} // namespace swf
