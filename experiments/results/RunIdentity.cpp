#include "results/RunIdentity.h"

#include <hdf5.h>

#include <cstdlib>

#include "results/Hdf5Writing.h"

namespace hopperlab {

namespace {

using namespace hdf5;

// A root attribute as text (variable- or fixed-length), or "" when missing.
std::string textAttribute(hid_t file, const char* name) {
    if (H5Aexists(file, name) <= 0) return "";
    Handle attr(H5Aopen(file, name, H5P_DEFAULT), H5Aclose, name);
    Handle type(H5Aget_type(attr.id), H5Tclose, name);
    if (H5Tget_class(type.id) != H5T_STRING) return "";
    Handle memType(H5Tcopy(H5T_C_S1), H5Tclose, name);
    check(H5Tset_cset(memType.id, H5Tget_cset(type.id)), name);
    if (H5Tis_variable_str(type.id) > 0) {
        check(H5Tset_size(memType.id, H5T_VARIABLE), name);
        char* text = nullptr;
        if (H5Aread(attr.id, memType.id, &text) < 0) return "";
        std::string value = text ? text : "";
        H5free_memory(text);
        return value;
    }
    std::string value(H5Tget_size(type.id), '\0');
    check(H5Tset_size(memType.id, value.size()), name);
    if (H5Aread(attr.id, memType.id, value.data()) < 0) return "";
    return value.substr(0, value.find('\0'));
}

// A root integer attribute, or -1 when missing.
long long integerAttributeOf(hid_t file, const char* name) {
    if (H5Aexists(file, name) <= 0) return -1;
    Handle attr(H5Aopen(file, name, H5P_DEFAULT), H5Aclose, name);
    long long value = -1;
    return H5Aread(attr.id, H5T_NATIVE_LLONG, &value) < 0 ? -1 : value;
}

std::string runName(const std::string& name, long long point, long long sample) {
    if (point < 0) return "the whole run '" + name + "'";
    return "a replay of point " + std::to_string(point) + ", sample " + std::to_string(sample) + " of '" + name + "'";
}

}  // namespace

std::string resultsOfAnotherRun(const std::string& path, const Experiment& run) {
    initHdf5();
    const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (id < 0) return "it cannot be opened as a results file, so it is not this run's to replace";
    Handle file(id, H5Fclose, path.c_str());
    if (H5Aexists(file.id, "parameter") > 0) return "it is the file of a search (hopperlab optimize), not a run's";
    if (H5Aexists(file.id, "experiment") <= 0 || H5Aexists(file.id, "name") <= 0)
        return "it is not a run's results file (a trajectory?)";
    const std::string name = textAttribute(file.id, "name");
    const long long point = integerAttributeOf(file.id, "replay_of_point"),
                    sample = integerAttributeOf(file.id, "replay_of_sample");
    const long long ownPoint = run.replayOf ? run.replayOf->point : -1,
                    ownSample = run.replayOf ? run.replayOf->sample : -1;
    if (name == run.name && point == ownPoint && (point < 0 || sample == ownSample)) return "";
    return "it holds the results of " + runName(name, point, sample) + ", and this is " +
           runName(run.name, ownPoint, ownSample) + "; choose another --out, or remove it yourself";
}

std::string searchOfAnotherExperiment(const std::string& path, const Experiment& search, const std::string& parameter) {
    initHdf5();
    const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (id < 0) return "it cannot be opened as a search's file, so it is not this search's to replace";
    Handle file(id, H5Fclose, path.c_str());
    if (H5Aexists(file.id, "parameter") <= 0) return "it is not the file of a search (a run's results?)";
    const std::string name = textAttribute(file.id, "name"), over = textAttribute(file.id, "parameter");
    if (name == search.name && over == parameter) return "";
    return "it holds the search of '" + name + "' over " + over + ", and this is of '" + search.name + "' over " +
           parameter + "; choose another --out, or remove it yourself";
}

}  // namespace hopperlab
