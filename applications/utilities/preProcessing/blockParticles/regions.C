#include "regions.H"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swf::blockParticles {

namespace {

Point toPoint(const Dictionary& d, const std::string& key, const std::vector<double>& v, double scale)
{
    if (v.size() == 2) return {scale * v[0], scale * v[1]};
    if (v.size() == 3) return {scale * v[0], scale * v[2]};      // OpenFOAM vector (x y z): y is the width
    d.error(key, "expected a point (x z) or a vector (x y z), found " + std::to_string(v.size()) + " numbers");
}

Point readPoint(const Dictionary& d, const std::string& key, double scale)
{
    return toPoint(d, key, d.get<std::vector<double>>(key), scale);
}

std::vector<Point> readPoints(const Dictionary& d, const std::string& key, double scale, std::size_t minCount)
{
    if (!d.found(key)) d.get<double>(key);   // raises "keyword missing" with the file and line
    const Entry* e = d.findEntry(key);
    std::vector<Point> pts;
    if (e->tokens.size() != 1 || e->tokens[0].kind != Token::Kind::list)
        d.error(key, "expected a list of points ((x z) (x z) ...)");
    for (const Token& t : e->tokens[0].list)
    {
        if (t.kind != Token::Kind::list) d.error(key, "expected a list of points ((x z) (x z) ...)");
        std::vector<double> v;
        for (const Token& c : t.list)
        {
            if (c.kind != Token::Kind::number) d.error(key, "a point holds numbers only");
            v.push_back(c.number);
        }
        pts.push_back(toPoint(d, key, v, scale));
    }
    if (pts.size() < minCount)
        d.error(key, "needs at least " + std::to_string(minCount) + " points, found " + std::to_string(pts.size()));
    return pts;
}

// Even-odd rule.
bool insidePolygon(const std::vector<Point>& poly, double x, double z)
{
    bool inside = false;
    for (std::size_t a = 0, b = poly.size() - 1; a < poly.size(); b = a++)
    {
        const auto& pa = poly[a];
        const auto& pb = poly[b];
        if ((pa[1] > z) != (pb[1] > z))
        {
            const double xc = pa[0] + (z - pa[1]) * (pb[0] - pa[0]) / (pb[1] - pa[1]);
            if (x < xc) inside = !inside;
        }
    }
    return inside;
}

void latticeInside(const std::vector<Point>& poly, double dx, std::vector<Point>& out)
{
    double xmin = poly[0][0], xmax = xmin, zmin = poly[0][1], zmax = zmin;
    for (const auto& p : poly)
    {
        xmin = std::min(xmin, p[0]); xmax = std::max(xmax, p[0]);
        zmin = std::min(zmin, p[1]); zmax = std::max(zmax, p[1]);
    }
    // Lattice anchored at the origin so that regions, walls and restarts share it.
    const long i0 = long(std::floor(xmin / dx)) - 1, i1 = long(std::ceil(xmax / dx)) + 1;
    const long k0 = long(std::floor(zmin / dx)) - 1, k1 = long(std::ceil(zmax / dx)) + 1;
    for (long k = k0; k <= k1; ++k)
        for (long i = i0; i <= i1; ++i)
        {
            const double x = (double(i) + 0.5) * dx, z = (double(k) + 0.5) * dx;
            if (insidePolygon(poly, x, z)) out.push_back({x, z});
        }
}

struct Segment
{
    Point a, b;
    double length;
    Point t, n;     // unit tangent, unit normal towards the wall side
};

double distanceToSegment(const Segment& s, const Point& p)
{
    const double px = p[0] - s.a[0], pz = p[1] - s.a[1];
    const double along = std::clamp(px * s.t[0] + pz * s.t[1], 0.0, s.length);
    const double ex = px - along * s.t[0], ez = pz - along * s.t[1];
    return std::hypot(ex, ez);
}

// Boundary particles in `layers` rows on one side of a polyline.
void layersAlongOutline(std::vector<Point> outline, int layers, bool rightSide, bool extendStart,
                        bool extendEnd, double dx, std::vector<Point>& out)
{
    const double band = layers * dx;
    auto extend = [&](Point& end, const Point& towards) {
        const double lx = end[0] - towards[0], lz = end[1] - towards[1];
        const double l = std::hypot(lx, lz);
        end = {end[0] + band * lx / l, end[1] + band * lz / l};
    };
    if (extendStart) extend(outline.front(), outline[1]);
    if (extendEnd) extend(outline.back(), outline[outline.size() - 2]);

    std::vector<Segment> segs;
    for (std::size_t s = 0; s + 1 < outline.size(); ++s)
    {
        Segment g{outline[s], outline[s + 1], 0, {0, 0}, {0, 0}};
        const double lx = g.b[0] - g.a[0], lz = g.b[1] - g.a[1];
        g.length = std::hypot(lx, lz);
        if (g.length <= 0) continue;
        g.t = {lx / g.length, lz / g.length};
        // Right of the walking direction is (t_z, -t_x).
        g.n = rightSide ? Point{g.t[1], -g.t[0]} : Point{-g.t[1], g.t[0]};
        segs.push_back(g);
    }

    for (std::size_t s = 0; s < segs.size(); ++s)
    {
        const Segment& g = segs[s];
        // The segment's own lattice, prolonged by the band at both ends so that the
        // outside of a joint is filled; each candidate is kept by its nearest segment only.
        const long j0 = -long(std::ceil(band / dx)) - 1;
        const long j1 = long(std::ceil((g.length + band) / dx)) + 1;
        for (int k = 0; k < layers; ++k)
            for (long j = j0; j <= j1; ++j)
            {
                const double along = (double(j) + 0.5) * dx, off = (k + 0.5) * dx;
                const Point p{g.a[0] + along * g.t[0] + off * g.n[0], g.a[1] + along * g.t[1] + off * g.n[1]};
                const double dOwn = distanceToSegment(g, p);
                if (dOwn >= band) continue;
                bool mine = true;
                for (std::size_t o = 0; o < segs.size() && mine; ++o)
                {
                    if (o == s) continue;
                    const double dOther = distanceToSegment(segs[o], p);
                    // Closest segment wins; on a tie (the outside of a joint) the earlier one.
                    if (dOther < dOwn - 1e-9 * dx || (o < s && dOther <= dOwn + 1e-9 * dx)) mine = false;
                }
                // An open outline ends square: nothing beyond its first and last points
                // (a closed one keeps the filling of its joint).
                const bool open = outline.front() != outline.back();
                if (open && ((s == 0 && along < 0) || (s + 1 == segs.size() && along > g.length))) mine = false;
                if (mine) out.push_back(p);
            }
    }
}

} // namespace

const std::vector<std::string>& regionTypes()
{
    static const std::vector<std::string> types{"fluidBox", "fluidPolygon", "wall", "slope", "body"};
    return types;
}

GeneratedRegion generateRegion(const Dictionary& d, const std::string& name, double scale, double dx)
{
    GeneratedRegion r;
    r.name = name;
    r.line = d.startLine();
    r.type = d.getWord("type", regionTypes());

    if (r.type == "fluidBox")
    {
        const Point lo = readPoint(d, "min", scale), hi = readPoint(d, "max", scale);
        if (!(hi[0] > lo[0] && hi[1] > lo[1])) d.error("max", "must be above and to the right of min");
        latticeInside({lo, {hi[0], lo[1]}, hi, {lo[0], hi[1]}}, dx, r.points);
    }
    else if (r.type == "fluidPolygon")
    {
        latticeInside(readPoints(d, "points", scale, 3), dx, r.points);
    }
    else
    {
        r.particleType = (r.type == "body") ? ParticleType::body : ParticleType::wall;
        const int layers = d.getOrDefault<int>("layers", 4);
        if (layers < 1) d.error("layers", "must be at least 1");
        const bool right = d.getWordOrDefault("side", {"right", "left"}, "right") == "right";
        std::vector<Point> outline;
        bool extendStart = false, extendEnd = false;
        if (r.type == "slope")
        {
            const Point toe = readPoint(d, "toe", scale);
            const double angle = d.get<double>("angle") * M_PI / 180.0;
            const double length = scale * d.get<double>("length");
            if (!(angle > 0 && angle < M_PI / 2)) d.error("angle", "must be between 0 and 90 degrees");
            if (!(length > 0)) d.error("length", "must be positive");
            outline = {toe, {toe[0] + length * std::cos(angle), toe[1] + length * std::sin(angle)}};
            extendStart = d.getOrDefault<bool>("extendStart", false);
            extendEnd = d.getOrDefault<bool>("extendEnd", false);
        }
        else
        {
            outline = readPoints(d, "outline", scale, 2);
            extendStart = d.getOrDefault<bool>("extendStart", false);
            extendEnd = d.getOrDefault<bool>("extendEnd", false);
        }
        layersAlongOutline(outline, layers, right, extendStart, extendEnd, dx, r.points);
    }
    d.checkNoUnknownKeys();
    return r;
}

} // namespace swf::blockParticles
