#include "functionObjectList.H"
#include "dictionary.H"
#include "functionObjectTable.H"

namespace packFoam
{

FunctionObjectList::FunctionObjectList(const Dictionary* functions)
{
    if (!functions) return;
    // `format csv;` beside the entries: the default of every entry that names none.
    FunctionObject::Format format = FunctionObject::Format::dat;
    if (functions->found("format") && !functions->isDict("format"))
        format = functions->getWord("format", FunctionObject::formatNames()) == "csv" ? FunctionObject::Format::csv
                                                                                  : FunctionObject::Format::dat;
    for (const auto& key : functions->keys())
    {
        if (!functions->isDict(key)) continue;
        const Dictionary& d = functions->subDict(key);
        if (!d.getOrDefault<bool>("enabled", true)) { d.markRead(); continue; }
        if (d.found("libs")) (void)d.lookupEntry("libs"); // OpenFOAM's libs: nothing to load here
        objects_.push_back(newFunctionObject(key, d));
        objects_.back()->setDefaultFormat(format);
        d.warnUnread();
    }
    due_.assign(objects_.size(), 0);
}

void FunctionObjectList::start(const std::filesystem::path& caseDir, const std::string& startTimeName, scalar t0,
                               const FunctionObjectState& s)
{
    for (auto& o : objects_)
    {
        o->open(caseDir, startTimeName, s);
        o->due(0, t0, 0); // the start time's slot is taken by this row
        o->write(t0, s);
    }
}

bool FunctionObjectList::due(label timeIndex, scalar t, scalar dt)
{
    bool any = false;
    for (std::size_t k = 0; k < objects_.size(); ++k)
    {
        due_[k] = objects_[k]->due(timeIndex, t, dt) ? 1 : 0;
        any = any || due_[k];
    }
    return any;
}

void FunctionObjectList::execute(scalar t, const FunctionObjectState& s)
{
    for (std::size_t k = 0; k < objects_.size(); ++k)
        if (due_[k]) objects_[k]->write(t, s);
}

bool FunctionObjectList::stopRequested() const
{
    for (const auto& o : objects_)
        if (o->stopRequested()) return true;
    return false;
}

void FunctionObjectList::writeState(const std::filesystem::path& timeDir) const
{
    if (objects_.empty()) return;
    Dictionary all("functionObjectProperties");
    for (const auto& o : objects_) o->writeState(all.subDictOrAdd(o->name()));
    const std::filesystem::path dir = timeDir / "uniform" / "functionObjects";
    std::filesystem::create_directories(dir);
    all.writeFile(dir / "functionObjectProperties", "dictionary", "functionObjectProperties");
}

void FunctionObjectList::readState(const std::filesystem::path& timeDir)
{
    const std::filesystem::path file = timeDir / "uniform" / "functionObjects" / "functionObjectProperties";
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) return;
    const Dictionary all = Dictionary::readFile(file);
    for (auto& o : objects_)
        if (all.isDict(o->name())) o->readState(all.subDict(o->name()));
}

std::string FunctionObjectList::stopMessage() const
{
    for (const auto& o : objects_)
        if (o->stopRequested()) return o->stopMessage();
    return "";
}

} // namespace packFoam
