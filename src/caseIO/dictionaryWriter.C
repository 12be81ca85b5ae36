// Writing a dictionary as an OpenFOAM file.

#include <algorithm>
#include <fstream>
#include <ostream>
#include <random>
#include <system_error>

#include "dictionary.H"

namespace swf {

using dictionaryDetail::quote;

namespace {

std::string keywordText(const std::string& k)
{
    return toString(Token::makeWord(k));
}

// Long lists of lists (points, regions) read better one item per line.
bool isLongListOfLists(const std::vector<Token>& tokens)
{
    return tokens.size() == 1 && tokens[0].kind == Token::Kind::list
        && std::all_of(tokens[0].list.begin(), tokens[0].list.end(),
                       [](const Token& t) { return t.kind == Token::Kind::list; })
        && joinTokens(tokens).size() > 72;
}

} // namespace

void Dictionary::write(std::ostream& os, int indent) const
{
    const std::string pad(4 * std::max(indent, 0), ' ');
    for (const auto& e : entries_)
    {
        const std::string key = keywordText(e.keyword);
        if (e.isDict())
        {
            os << pad << key << '\n' << pad << "{\n";
            e.dict->write(os, indent + 1);
            os << pad << "}\n";
            continue;
        }
        if (isLongListOfLists(e.tokens))
        {
            os << pad << key << '\n' << pad << "(\n";
            for (const Token& item : e.tokens[0].list)
                os << pad << "    " << toString(item) << '\n';
            os << pad << ");\n";
            continue;
        }
        // OpenFOAM aligns values at column 16.
        os << pad << key << std::string(key.size() < 15 ? 16 - key.size() : 1, ' ')
           << joinTokens(e.tokens) << ";\n";
    }
}

void Dictionary::writeFile(std::ostream& os, const std::string& objectName, const std::string& location) const
{
    os << "/*--------------------------------*- C++ -*----------------------------------*\\\n"
          "| sphWaveFoam: SPH numerical wave tank                                        |\n"
          "\\*---------------------------------------------------------------------------*/\n"
          "FoamFile\n{\n"
          "    version     2.0;\n"
          "    format      ascii;\n"
          "    class       dictionary;\n";
    if (!location.empty())
        os << "    location    " << quote(location) << ";\n";
    os << "    object      " << keywordText(objectName) << ";\n}\n"
          "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
    write(os, 0);
    os << "\n// ************************************************************************* //\n";
}

void Dictionary::writeFile(const std::filesystem::path& file, const std::string& location) const
{
    // The temporary is in the target's folder so the rename cannot cross file systems.
    std::random_device rd;
    std::filesystem::path tmp = file;
    tmp += ".tmp" + std::to_string(rd());
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out)
            fatal("cannot write '" + tmp.string() + "': check that the folder exists and is writable");
        writeFile(out, file.filename().string(), location);
        out.flush();
        if (!out)
        {
            out.close();
            std::error_code ec;
            std::filesystem::remove(tmp, ec);
            fatal("failed writing '" + tmp.string() + "' (disk full?)");
        }
    }
    std::error_code ec;
    std::filesystem::rename(tmp, file, ec);
    if (ec)
    {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        fatal("cannot rename '" + tmp.string() + "' to '" + file.string() + "': " + ec.message());
    }
}

} // namespace swf
