#include "wallContacts.H"

#include <algorithm>
#include <unordered_map>

namespace packFoam
{

WallContacts::WallContacts(const Box& box)
{
    for (int f = 0; f < 6; ++f)
        if (box.isWall(f)) faces_.push_back(f);
}

void WallContacts::permute(const std::vector<std::size_t>& order)
{
    std::vector<vector> out(deltaT_.size());
    std::vector<std::uint8_t> held(held_.size(), 0);
    for (std::size_t k = 0; k < order.size(); ++k)
    {
        for (int f = 0; f < 6; ++f) out[6 * k + std::size_t(f)] = deltaT_[6 * order[k] + std::size_t(f)];
        held[k] = held_[order[k]];
    }
    deltaT_.swap(out);
    held_.swap(held);
}

ContactHistory WallContacts::exportHistory(const ParticleCloud& cloud) const
{
    ContactHistory out;
    for (std::size_t p = 0; p < cloud.size(); ++p)
        for (int f = 0; f < 6; ++f)
        {
            const vector& d = deltaT_[6 * p + std::size_t(f)];
            if (d.squaredNorm() > 0) out.push_back({cloud.origId()[p], ContactHistoryRecord::wallId(f), d});
        }
    std::sort(out.begin(), out.end(), [](const ContactHistoryRecord& a, const ContactHistoryRecord& b) {
        return a.idI != b.idI ? a.idI < b.idI : a.idJ > b.idJ;
    });
    return out;
}

void WallContacts::importHistory(const ContactHistory& records, const ParticleCloud& cloud)
{
    resize(cloud.size());
    std::unordered_map<label, std::size_t> index;
    for (std::size_t p = 0; p < cloud.size(); ++p) index[cloud.origId()[p]] = p;
    for (const auto& r : records)
    {
        if (!r.isWall()) continue;
        const auto it = index.find(r.idI);
        if (it != index.end() && r.wallIndex() >= 0 && r.wallIndex() < 6) deltaT(it->second, r.wallIndex()) = r.deltaT;
    }
}

} // namespace packFoam
