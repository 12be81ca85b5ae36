#include "bodyMotion.H"

namespace swf {

BodyMotion::BodyMotion(const ParticleSet& particles, const std::string& bodyName, const Dictionary& dict)
    : bodyName_(bodyName), bodyId_(particles.bodyIndex(bodyName))
{
    if (bodyId_ < 0)
    {
        std::string known;
        for (const auto& b : particles.bodyNames) known += " " + b;
        dict.error("body", "no moving body '" + bodyName + "' in the particles; bodies of blockParticlesDict:" +
                               (known.empty() ? std::string(" none (add a region of type body)") : known));
    }
}

void BodyMotion::move(ParticleSet& P, double t) const
{
    const std::size_t n = P.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
    {
        if (P.bodyId[i] != bodyId_) continue;
        const Kinematics k = kinematics(P.x0[i], P.z0[i], t);
        P.x[i] = k.x;
        P.z[i] = k.z;
        P.u[i] = k.u;
        P.w[i] = k.w;
    }
}

} // namespace swf
