// The co-simulation's per-step reads, compiled against SUMO's C++ API (libsumo).
//
// One call of step() advances SUMO one step and reads what the loop needs after every step:
// the time, the persons that departed and arrived, the vehicles that arrived, the running
// vehicles and the route index of each. The pose of every running vehicle and the persons
// near every vehicle marked with watch() (every step, also with nobody near) are kept here, handed over in bulk by
// drain_poses() and drain_near(). The per-call API of libsumo's Python module costs a
// conversion into Python objects per value (tuples, dicts of dicts); here the values are
// read in C++ and stay plain doubles until a bulk hand-over.
//
// It calls the SUMO that libsumo's Python module (_libsumo.so) has loaded in this process:
// the module is linked against that library, which the dynamic loader then shares. Values
// are SUMO's doubles, unchanged: the Python code derives from them exactly what it would
// derive from libsumo's own results.

#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <chrono>
#include <ctime>
#include <exception>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <libsumo/libsumo.h>

namespace {

// TraCI variable ids of the person context subscription (position, speed, angle).
constexpr int VAR_POSITION = 0x42;
constexpr int VAR_SPEED = 0x40;
constexpr int VAR_ANGLE = 0x43;

PyObject* g_error = nullptr;  // stepper.Error: SUMO's message of a failed call

double g_step_s = 0.0;  // wall time inside SUMO's steps since reset() (s)
bool g_cpu_on = false;  // measure_cpu(): also the thread's CPU time inside SUMO's steps
double g_cpu_s = 0.0;

double thread_cpu_s() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
std::set<std::string> g_watched;  // vehicles whose persons-near subscription is read

// vehicle names, indexed by the buffers
std::vector<std::string> g_names;

int name_index(const std::string& name) {
    for (size_t i = 0; i < g_names.size(); ++i) {
        if (g_names[i] == name) {
            return static_cast<int>(i);
        }
    }
    g_names.push_back(name);
    return static_cast<int>(g_names.size() - 1);
}

// poses: one row per running vehicle and step
std::vector<double> g_pose_t, g_pose_x, g_pose_y, g_pose_angle;
std::vector<int> g_pose_vehicle;

// persons near a watched vehicle: one row per (vehicle, step), also with nobody near (a
// sensor frame all the same), and one per person of it (sorted by id, as std::map keeps them)
std::vector<double> g_near_t, g_near_x, g_near_y, g_near_angle;
std::vector<int> g_near_vehicle;
std::vector<long long> g_near_count;
std::vector<std::string> g_person_id;
std::vector<double> g_person_x, g_person_y, g_person_speed, g_person_angle;

// the last step's vehicle list, and its Python tuple (the same object while unchanged)
std::vector<std::string> g_last_vehicles;
PyObject* g_last_vehicle_tuple = nullptr;

PyObject* str_tuple(const std::vector<std::string>& v) {
    PyObject* t = PyTuple_New(static_cast<Py_ssize_t>(v.size()));
    if (t == nullptr) {
        return nullptr;
    }
    for (size_t i = 0; i < v.size(); ++i) {
        PyObject* s = PyUnicode_FromStringAndSize(v[i].data(), static_cast<Py_ssize_t>(v[i].size()));
        if (s == nullptr) {
            Py_DECREF(t);
            return nullptr;
        }
        PyTuple_SET_ITEM(t, static_cast<Py_ssize_t>(i), s);
    }
    return t;
}

template <typename T>
PyObject* as_bytes(const std::vector<T>& v) {
    return PyBytes_FromStringAndSize(reinterpret_cast<const char*>(v.data()),
                                     static_cast<Py_ssize_t>(v.size() * sizeof(T)));
}

double scalar(const libsumo::TraCIResults& vars, int key) {
    auto it = vars.find(key);
    if (it == vars.end()) {
        throw std::runtime_error("a context subscription result lacks a variable");
    }
    auto d = std::dynamic_pointer_cast<libsumo::TraCIDouble>(it->second);
    if (!d) {
        throw std::runtime_error("a context subscription variable is not a double");
    }
    return d->value;
}

void read_near(const std::string& vid, int vi, double t, double x, double y, double angle) {
    const libsumo::SubscriptionResults res = libsumo::Vehicle::getContextSubscriptionResults(vid);
    g_near_t.push_back(t);
    g_near_vehicle.push_back(vi);
    g_near_x.push_back(x);
    g_near_y.push_back(y);
    g_near_angle.push_back(angle);
    g_near_count.push_back(static_cast<long long>(res.size()));
    for (const auto& kv : res) {
        auto it = kv.second.find(VAR_POSITION);
        auto pos = it == kv.second.end()
                       ? nullptr
                       : std::dynamic_pointer_cast<libsumo::TraCIPosition>(it->second);
        if (!pos) {
            throw std::runtime_error("a context subscription result lacks the position");
        }
        g_person_id.push_back(kv.first);
        g_person_x.push_back(pos->x);
        g_person_y.push_back(pos->y);
        g_person_speed.push_back(scalar(kv.second, VAR_SPEED));
        g_person_angle.push_back(scalar(kv.second, VAR_ANGLE));
    }
}

PyObject* fail(const char* what) {
    PyErr_SetString(g_error, what);
    return nullptr;
}

// the route indices of the last step's vehicles (as g_last_vehicles)
std::vector<int> g_last_index;

// One SUMO step and its reads (the poses and persons near are buffered). Returns whether the
// step holds something the loop acts on: a person departed or arrived, a vehicle arrived, the
// running vehicles or a route index changed, or the time reached ``until_s``.
bool advance(double until_s, double& t, std::vector<std::string>& departed,
             std::vector<std::string>& arrived, std::vector<std::string>& left,
             std::vector<std::string>& vehicles, std::vector<int>& index) {
    const double c0 = g_cpu_on ? thread_cpu_s() : 0.0;
    const auto t0 = std::chrono::steady_clock::now();
    libsumo::Simulation::step(0.0);
    g_step_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (g_cpu_on) {
        g_cpu_s += thread_cpu_s() - c0;
    }
    t = libsumo::Simulation::getTime();
    departed = libsumo::Simulation::getDepartedPersonIDList();
    arrived = libsumo::Simulation::getArrivedPersonIDList();
    left = libsumo::Simulation::getArrivedIDList();
    vehicles = libsumo::Vehicle::getIDList();
    index.assign(vehicles.size(), 0);
    for (size_t k = 0; k < vehicles.size(); ++k) {
        const std::string& vid = vehicles[k];
        const libsumo::TraCIPosition p = libsumo::Vehicle::getPosition(vid);
        const double angle = libsumo::Vehicle::getAngle(vid);
        index[k] = libsumo::Vehicle::getRouteIndex(vid);
        const int vi = name_index(vid);
        g_pose_t.push_back(t);
        g_pose_vehicle.push_back(vi);
        g_pose_x.push_back(p.x);
        g_pose_y.push_back(p.y);
        g_pose_angle.push_back(angle);
        if (g_watched.count(vid) != 0) {
            read_near(vid, vi, t, p.x, p.y, angle);
        }
    }
    // the same comparison as the loop's own: a poll is due when due <= t + 1e-9
    return !departed.empty() || !arrived.empty() || !left.empty() || vehicles != g_last_vehicles
           || index != g_last_index || until_s <= t + 1e-9;
}

PyObject* step_result(double t, const std::vector<std::string>& departed,
                      const std::vector<std::string>& arrived,
                      const std::vector<std::string>& left, std::vector<std::string>& vehicles,
                      const std::vector<int>& index, long steps) {
    {
        g_last_index = index;
        if (g_last_vehicle_tuple == nullptr || vehicles != g_last_vehicles) {
            PyObject* tup = str_tuple(vehicles);
            if (tup == nullptr) {
                return nullptr;
            }
            Py_XDECREF(g_last_vehicle_tuple);
            g_last_vehicle_tuple = tup;
            g_last_vehicles.swap(vehicles);
        }
        PyObject* idx = PyTuple_New(static_cast<Py_ssize_t>(index.size()));
        if (idx == nullptr) {
            return nullptr;
        }
        for (size_t k = 0; k < index.size(); ++k) {
            PyTuple_SET_ITEM(idx, static_cast<Py_ssize_t>(k), PyLong_FromLong(index[k]));
        }
        PyObject* dep = str_tuple(departed);
        PyObject* arr = str_tuple(arrived);
        PyObject* lft = str_tuple(left);
        if (dep == nullptr || arr == nullptr || lft == nullptr) {
            Py_XDECREF(dep);
            Py_XDECREF(arr);
            Py_XDECREF(lft);
            Py_DECREF(idx);
            return nullptr;
        }
        Py_INCREF(g_last_vehicle_tuple);
        if (steps < 0) {
            return Py_BuildValue("(dNNNNN)", t, dep, arr, lft, g_last_vehicle_tuple, idx);
        }
        return Py_BuildValue("(dNNNNNl)", t, dep, arr, lft, g_last_vehicle_tuple, idx, steps);
    }
}

PyObject* step(PyObject*, PyObject*) {
    try {
        double t = 0.0;
        std::vector<std::string> departed, arrived, left, vehicles;
        std::vector<int> index;
        advance(0.0, t, departed, arrived, left, vehicles, index);
        return step_result(t, departed, arrived, left, vehicles, index, -1);
    } catch (const std::exception& e) {
        return fail(e.what());
    } catch (...) {
        return fail("SUMO failed (an unknown C++ exception)");
    }
}

// Up to ``max_steps`` steps, ending after the first that holds something the loop acts on
// (advance()): the steps before it hold nothing but buffered poses and persons near, so the
// loop would have done nothing in them. Returns step()'s tuple and the number of steps.
PyObject* step_until(PyObject*, PyObject* args) {
    long max_steps = 1;
    double until_s = 0.0;
    if (!PyArg_ParseTuple(args, "ld", &max_steps, &until_s)) {
        return nullptr;
    }
    try {
        double t = 0.0;
        std::vector<std::string> departed, arrived, left, vehicles;
        std::vector<int> index;
        long steps = 0;
        do {
            ++steps;
            if (advance(until_s, t, departed, arrived, left, vehicles, index)) {
                break;
            }
        } while (steps < max_steps);
        return step_result(t, departed, arrived, left, vehicles, index, steps);
    } catch (const std::exception& e) {
        return fail(e.what());
    } catch (...) {
        return fail("SUMO failed (an unknown C++ exception)");
    }
}

void clear_poses() {
    g_pose_t.clear();
    g_pose_x.clear();
    g_pose_y.clear();
    g_pose_angle.clear();
    g_pose_vehicle.clear();
}

void clear_near() {
    g_near_t.clear();
    g_near_x.clear();
    g_near_y.clear();
    g_near_angle.clear();
    g_near_vehicle.clear();
    g_near_count.clear();
    g_person_id.clear();
    g_person_x.clear();
    g_person_y.clear();
    g_person_speed.clear();
    g_person_angle.clear();
}

PyObject* reset(PyObject*, PyObject*) {
    g_step_s = 0.0;
    g_cpu_s = 0.0;
    g_watched.clear();
    g_names.clear();
    g_last_vehicles.clear();
    g_last_index.clear();
    Py_CLEAR(g_last_vehicle_tuple);
    clear_poses();
    clear_near();
    Py_RETURN_NONE;
}

PyObject* watch(PyObject*, PyObject* args) {
    const char* vid = nullptr;
    if (!PyArg_ParseTuple(args, "s", &vid)) {
        return nullptr;
    }
    g_watched.insert(vid);
    Py_RETURN_NONE;
}

PyObject* step_seconds(PyObject*, PyObject*) {
    return PyFloat_FromDouble(g_step_s);
}

PyObject* measure_cpu(PyObject*, PyObject* args) {
    int on = 0;
    if (!PyArg_ParseTuple(args, "p", &on)) {
        return nullptr;
    }
    g_cpu_on = on != 0;
    Py_RETURN_NONE;
}

PyObject* cpu_seconds(PyObject*, PyObject*) {
    return PyFloat_FromDouble(g_cpu_s);
}

PyObject* names() {
    return str_tuple(g_names);
}

PyObject* drain_poses(PyObject*, PyObject*) {
    PyObject* out = Py_BuildValue("(NNNNNN)", names(), as_bytes(g_pose_t), as_bytes(g_pose_vehicle),
                                  as_bytes(g_pose_x), as_bytes(g_pose_y), as_bytes(g_pose_angle));
    if (out != nullptr) {
        clear_poses();
    }
    return out;
}

PyObject* drain_near(PyObject*, PyObject*) {
    PyObject* ids = str_tuple(g_person_id);
    if (ids == nullptr) {
        return nullptr;
    }
    PyObject* out = Py_BuildValue(
        "(NNNNNNNNNNNN)", names(), as_bytes(g_near_t), as_bytes(g_near_vehicle),
        as_bytes(g_near_x), as_bytes(g_near_y), as_bytes(g_near_angle), as_bytes(g_near_count),
        ids, as_bytes(g_person_x), as_bytes(g_person_y), as_bytes(g_person_speed),
        as_bytes(g_person_angle));
    if (out != nullptr) {
        clear_near();
    }
    return out;
}

PyMethodDef METHODS[] = {
    {"step", step, METH_NOARGS,
     "Advance SUMO one step: (t, departed, arrived, arrived vehicles, vehicles, route indices)."},
    {"step_until", step_until, METH_VARARGS,
     "step_until(max_steps, until_s): steps until one holds an event or the time reaches "
     "until_s: step()'s tuple and the number of steps."},
    {"reset", reset, METH_NOARGS, "Forget the buffers, the watched vehicles and the step time."},
    {"watch", watch, METH_VARARGS, "Read the persons-near subscription of this vehicle."},
    {"step_seconds", step_seconds, METH_NOARGS, "Wall time inside SUMO's steps (s)."},
    {"measure_cpu", measure_cpu, METH_VARARGS,
     "measure_cpu(on): also sum the thread's CPU time inside SUMO's steps (for benchmarks)."},
    {"cpu_seconds", cpu_seconds, METH_NOARGS, "CPU time inside SUMO's steps (s), if measured."},
    {"drain_poses", drain_poses, METH_NOARGS,
     "(names, t, vehicle, x, y, angle) of the buffered poses, as bytes; emptied."},
    {"drain_near", drain_near, METH_NOARGS,
     "(names, t, vehicle, x, y, angle, count, ids, px, py, speed, person angle); emptied."},
    {nullptr, nullptr, 0, nullptr},
};

PyModuleDef MODULE = {PyModuleDef_HEAD_INIT, "_stepper", nullptr, -1, METHODS};

}  // namespace

PyMODINIT_FUNC PyInit__stepper(void) {
    PyObject* m = PyModule_Create(&MODULE);
    if (m == nullptr) {
        return nullptr;
    }
    g_error = PyErr_NewException("_stepper.Error", PyExc_RuntimeError, nullptr);
    if (g_error == nullptr || PyModule_AddObjectRef(m, "Error", g_error) < 0) {
        Py_DECREF(m);
        return nullptr;
    }
    return m;
}
