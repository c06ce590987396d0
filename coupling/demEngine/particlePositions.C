#include "particlePositions.H"
#include <fstream>
#include <sstream>
#include <cstdlib>
#include <cerrno>
#include <iomanip>

Foam::particlePositions::particlePositions
(
    const dictionary& demDict,
    const Time& runTime,
    const boundBox& box
)
:
    file_(demDict.get<fileName>("positionsFile")),
    path_(),
    type_(demDict.getOrDefault<label>("positionsType", 1)),
    density_(demDict.get<scalar>("positionsDensity")),
    rows_()
{
    fileName f(file_);
    f.expand();
    path_ = f.isAbsolute() ? f : runTime.globalPath()/f;
    if (type_ < 1)
    {
        FatalIOErrorInFunction(demDict)
            << "positionsType " << type_ << ": LIGGGHTS atom types start at 1"
            << exit(FatalIOError);
    }
    if (!(density_ > 0))
    {
        FatalIOErrorInFunction(demDict)
            << "positionsDensity " << density_ << " [kg/m^3] must be positive"
            << exit(FatalIOError);
    }
    read(demDict, box);
}


void Foam::particlePositions::read(const dictionary& demDict, const boundBox& box)
{
    std::ifstream in(path_.c_str());
    if (!in)
    {
        FatalIOErrorInFunction(demDict)
            << "positionsFile " << path_.c_str() << " cannot be read"
            << exit(FatalIOError);
    }
    auto bad = [&](const label lineNo, const std::string& why)
    {
        FatalIOErrorInFunction(demDict)
            << "positionsFile " << path_.c_str() << " line " << lineNo << ": " << why.c_str()
            << nl << "    each line is 'x y z d' or 'x y z d u v w' (SI units;"
            << " '#' starts a comment)" << exit(FatalIOError);
    };

    DynamicList<FixedList<scalar, 7>> rows;
    std::string line;
    label lineNo = 0;
    while (std::getline(in, line))
    {
        ++lineNo;
        for (const char* mark : {"#", "//"})
        {
            const auto c = line.find(mark);
            if (c != std::string::npos) line.erase(c);
        }
        std::istringstream words(line);
        std::vector<std::string> cols;
        for (std::string w; words >> w;) cols.push_back(w);
        if (cols.empty()) continue;
        if (cols.size() != 4 && cols.size() != 7)
        {
            bad(lineNo, std::to_string(cols.size()) + " columns, not 4 or 7");
        }
        FixedList<scalar, 7> r(Zero);
        for (size_t i = 0; i < cols.size(); ++i)
        {
            char* end = nullptr;
            errno = 0;
            const double v = std::strtod(cols[i].c_str(), &end);
            if (errno != 0 || *end != '\0' || !std::isfinite(v))
            {
                bad(lineNo, "column " + std::to_string(i + 1) + " '" + cols[i] + "' is not a number");
            }
            r[i] = v;
        }
        if (!(r[3] > 0))
        {
            bad(lineNo, "diameter " + cols[3] + " must be positive");
        }
        const point p(r[0], r[1], r[2]);
        if (!box.contains(p))
        {
            OStringStream os;
            os << "centre " << p << " is outside the fluid mesh's box " << box;
            bad(lineNo, os.str());
        }
        rows.append(r);
    }
    if (rows.empty())
    {
        FatalIOErrorInFunction(demDict)
            << "positionsFile " << path_.c_str() << " holds no particle" << exit(FatalIOError);
    }
    rows_.transfer(rows);
}


void Foam::particlePositions::writeData(const fileName& dataFile, const label firstId) const
{
    if (!Pstream::master()) return;
    mkDir(dataFile.path());
    std::ofstream out(dataFile.c_str());
    out << std::setprecision(17);
    out << "particles from " << path_ << "\n\n" << rows_.size() << " atoms\n\nAtoms\n\n";
    // granular: id type diameter density x y z
    forAll(rows_, i)
    {
        const auto& r = rows_[i];
        out << firstId + i << ' ' << type_ << ' ' << r[3] << ' ' << density_ << ' '
            << r[0] << ' ' << r[1] << ' ' << r[2] << '\n';
    }
    // id vx vy vz omegax omegay omegaz
    out << "\nVelocities\n\n";
    forAll(rows_, i)
    {
        const auto& r = rows_[i];
        out << firstId + i << ' ' << r[4] << ' ' << r[5] << ' ' << r[6] << " 0 0 0\n";
    }
    out.close();
    if (!out)
    {
        FatalErrorInFunction
            << "could not write " << dataFile << exit(FatalError);
    }
}
