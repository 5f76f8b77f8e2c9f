#include "neighbourList.H"
#include "cellGrid.H"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numeric>
#include <unordered_map>

#ifdef PACKFOAM_OPENMP
#include <omp.h>
#endif

namespace packFoam
{

namespace
{

struct PairKeyHash
{
    std::size_t operator()(const std::pair<label, label>& k) const
    {
        return std::hash<label>()(k.first) * 1000003u ^ std::hash<label>()(k.second);
    }
};

using HistoryMap = std::unordered_map<std::pair<label, label>, vector, PairKeyHash>;

struct Candidate
{
    int j;
    vector shift;
};

} // namespace

NeighbourList::NeighbourList(scalar skin, scalar rangeFactor, bool keepHistory)
: skin_(skin), rangeFactor_(rangeFactor), keepHistory_(keepHistory)
{}

bool NeighbourList::needsRebuild(const std::vector<vector>& positions) const
{
    if (positionAtBuild_.size() != positions.size()) return true;
    const scalar limit2 = 0.25 * skin_ * skin_;
    const std::size_t n = positions.size();
    int rebuild = 0;
#pragma omp parallel for reduction(| : rebuild) schedule(static) if (n > cheapLoopThreshold)
    for (std::size_t i = 0; i < n; ++i)
        if ((positions[i] - positionAtBuild_[i]).squaredNorm() > limit2) rebuild = 1;
    return rebuild != 0;
}

void NeighbourList::build(const ParticleCloud& cloud, const Box& box)
{
    const auto& x = cloud.position();
    const auto& R = cloud.radius();
    const auto& id = cloud.origId();
    const std::size_t n = x.size();

    // Collect the old history by id pair, oriented from the lower origId.
    HistoryMap history;
    if (keepHistory_)
    {
        for (std::size_t i = 0; i + 1 < offset_.size(); ++i)
            for (int k = offset_[i]; k < offset_[i + 1]; ++k)
            {
                const vector& d = deltaT_[std::size_t(k)];
                if (d.squaredNorm() == 0) continue;
                const label a = origIdAtBuild_[2 * std::size_t(k)], b = origIdAtBuild_[2 * std::size_t(k) + 1];
                if (a < b) history[{a, b}] = d;
                else history[{b, a}] = -d;
            }
        for (const auto& r : pending_)
        {
            if (r.isWall()) continue;
            if (r.idI < r.idJ) history[{r.idI, r.idJ}] = r.deltaT;
            else history[{r.idJ, r.idI}] = -r.deltaT;
        }
        pending_.clear();
    }

    scalar Rmax = 0;
    for (scalar r : R) Rmax = std::max(Rmax, r);
    const scalar range = rangeFactor_ * 2 * Rmax + skin_;
    CellGrid grid;
    grid.build(x, box, range);
    const auto dims = grid.dims();
    const bool periodic = box.anyPeriodic();

    // Stencil of neighbouring cells, without duplicates where a periodic axis has < 3 cells.
    std::vector<std::array<int, 3>> offsets;
    for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) offsets.push_back({dx, dy, dz});

    const auto& cellStart = grid.cellStart();
    const auto& cellParticles = grid.cellParticles();

    std::vector<std::vector<Candidate>> perParticle(n);
#pragma omp parallel for schedule(dynamic, 64) if (n > 1024)
    for (std::size_t i = 0; i < n; ++i)
    {
        const auto c = grid.cellOf(x[i]);
        int visited[27];
        int nVisited = 0;
        std::vector<Candidate>& list = perParticle[i];
        for (const auto& o : offsets)
        {
            std::array<int, 3> cc{c[0] + o[0], c[1] + o[1], c[2] + o[2]};
            bool skip = false;
            for (int a = 0; a < 3; ++a)
            {
                if (cc[a] < 0 || cc[a] >= dims[a])
                {
                    if (box.periodic(a)) cc[a] = (cc[a] + dims[a]) % dims[a];
                    else skip = true;
                }
            }
            if (skip) continue;
            const int cell = grid.cellIndex(cc[0], cc[1], cc[2]);
            // A periodic axis with fewer than 3 cells wraps onto the same cell twice.
            if (std::find(visited, visited + nVisited, cell) != visited + nVisited) continue;
            visited[nVisited++] = cell;
            for (int s = cellStart[std::size_t(cell)]; s < cellStart[std::size_t(cell) + 1]; ++s)
            {
                const int j = cellParticles[std::size_t(s)];
                if (j <= int(i)) continue;
                const vector raw = x[i] - x[std::size_t(j)];
                const vector d = periodic ? box.minimumImage(raw) : raw;
                const scalar cut = rangeFactor_ * (R[i] + R[std::size_t(j)]) + skin_;
                if (d.squaredNorm() < cut * cut) list.push_back({j, raw - d});
            }
        }
        std::sort(list.begin(), list.end(), [](const Candidate& a, const Candidate& b) { return a.j < b.j; });
    }

    offset_.assign(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i) offset_[i + 1] = offset_[i] + int(perParticle[i].size());
    const std::size_t m = std::size_t(offset_[n]);
    partner_.resize(m);
    if (periodic) shift_.resize(m); else shift_.clear();
    if (keepHistory_) deltaT_.assign(m, vector::Zero()); else deltaT_.clear();
    origIdAtBuild_.resize(keepHistory_ ? 2 * m : 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        int k = offset_[i];
        for (const Candidate& cnd : perParticle[i])
        {
            partner_[std::size_t(k)] = cnd.j;
            if (periodic) shift_[std::size_t(k)] = cnd.shift;
            if (keepHistory_)
            {
                const label a = id[i], b = id[std::size_t(cnd.j)];
                origIdAtBuild_[2 * std::size_t(k)] = a;
                origIdAtBuild_[2 * std::size_t(k) + 1] = b;
                if (!history.empty())
                {
                    const auto it = history.find(a < b ? std::make_pair(a, b) : std::make_pair(b, a));
                    if (it != history.end()) deltaT_[std::size_t(k)] = a < b ? it->second : vector(-it->second);
                }
            }
            ++k;
        }
    }

    // Reverse list: for p, pairs (i, p) by ascending i (the loop order above).
    reverseOffset_.assign(n + 1, 0);
    for (std::size_t k = 0; k < m; ++k) ++reverseOffset_[std::size_t(partner_[k]) + 1];
    for (std::size_t p = 0; p < n; ++p) reverseOffset_[p + 1] += reverseOffset_[p];
    reversePair_.resize(m);
    std::vector<int> fill(reverseOffset_.begin(), reverseOffset_.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
        for (int k = offset_[i]; k < offset_[i + 1]; ++k)
            reversePair_[std::size_t(fill[std::size_t(partner_[std::size_t(k)])]++)] = k;

    positionAtBuild_ = x;
    ++nBuilds_;
    static std::atomic<std::uint64_t> builds{0};
    buildStamp_ = ++builds;
}

ContactHistory NeighbourList::exportHistory(const ParticleCloud& cloud) const
{
    ContactHistory out;
    if (!keepHistory_) return out;
    (void)cloud; // ids are those at the last build: indices may have been re-sorted since
    for (std::size_t i = 0; i + 1 < offset_.size(); ++i)
        for (int k = offset_[i]; k < offset_[i + 1]; ++k)
        {
            const vector& d = deltaT_[std::size_t(k)];
            if (d.squaredNorm() == 0) continue;
            const label a = origIdAtBuild_[2 * std::size_t(k)], b = origIdAtBuild_[2 * std::size_t(k) + 1];
            if (a < b) out.push_back({a, b, d});
            else out.push_back({b, a, -d});
        }
    std::sort(out.begin(), out.end(), [](const ContactHistoryRecord& p, const ContactHistoryRecord& q) {
        return p.idI != q.idI ? p.idI < q.idI : p.idJ < q.idJ;
    });
    return out;
}

void NeighbourList::importHistory(const ContactHistory& records) { pending_ = records; }

} // namespace packFoam
