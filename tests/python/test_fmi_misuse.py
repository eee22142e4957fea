"""FMI misuse against the shipped FMUs (issue 2's list, for body.fmu and controller.fmu alike).

The shared FMI layer has its own misuse suite in Rust (fmi-export/tests/c_api.rs, on a test
model); this one drives the packaged binaries through FMPy's ctypes bindings, as another
importer would: calls in the wrong state, unknown value references, NaN inputs, null
pointers, bad steps, a double free, 100 instances at once and two threads stepping their own
instances. Each misuse must return fmi2Error (FMPy raises FMICallException), after which the
instance is in FMI's Error state (getters still answer) until fmi2Reset makes it usable again;
none may crash the process, which would fail the whole pytest run.
"""
import math
import threading

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2Real, fmi2ValueReference

# (FMU fixture, an input, an output) of each shipped FMU.
CASES = [("body_fmu", "hip_l.torque", "hip_l.angle"), ("controller_fmu", "hip_l.angle", "hip_l.torque")]


class Instance:
    def __init__(self, fmu_path, unzipdir, name="misuse"):
        md = read_model_description(fmu_path)
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate()

    def initialize(self, start_values=None):
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        for name, value in (start_values or {}).items():
            self.fmu.setReal([self.vr[name]], [value])
        self.fmu.exitInitializationMode()

    def steps_then_frees(self, output_name):
        """One more step works and gives a finite output; then the instance is ended."""
        self.fmu.doStep(0.0, 1e-3)
        assert math.isfinite(self.get(output_name))
        self.fmu.terminate()
        self.fmu.freeInstance()

    def get(self, name):
        return self.fmu.getReal([self.vr[name]])[0]


@pytest.fixture(params=CASES, ids=["body", "controller"])
def case(request, tmp_path):
    fixture, input_name, output_name = request.param
    fmu_path = request.getfixturevalue(fixture)
    unzipdir = extract(fmu_path, unzipdir=str(tmp_path / "unzipped"))
    return fmu_path, unzipdir, input_name, output_name


def refused(call, *args):
    with pytest.raises(FMICallException):
        call(*args)


def refused_then_reset(inst, call, *args):
    """The misuse is refused; the instance then reports the Error state and recovers by reset."""
    refused(call, *args)
    refused(inst.fmu.doStep, 0.0, 1e-3)   # in Error state: nothing but getters, reset, free
    inst.fmu.reset()
    inst.initialize()


def test_calls_in_the_wrong_state_are_refused(case):
    fmu_path, unzipdir, input_name, output_name = case
    inst = Instance(fmu_path, unzipdir)
    refused(inst.fmu.doStep, 0.0, 1e-3)           # before initialisation
    inst.fmu.reset()
    refused(inst.fmu.exitInitializationMode)      # not in Initialization Mode
    inst.fmu.reset()
    inst.initialize()
    refused_then_reset(inst, inst.fmu.enterInitializationMode)   # not again after initialisation
    inst.fmu.doStep(0.0, 1e-3)
    inst.fmu.terminate()
    refused(inst.fmu.doStep, 1e-3, 1e-3)          # after terminate
    inst.fmu.reset()                              # back to Instantiated, usable again
    inst.initialize()
    inst.steps_then_frees(output_name)


def test_bad_references_values_pointers_and_steps_are_refused(case):
    fmu_path, unzipdir, input_name, output_name = case
    inst = Instance(fmu_path, unzipdir)
    inst.initialize()
    fmu = inst.fmu
    refused_then_reset(inst, fmu.getReal, [999_999])
    refused_then_reset(inst, fmu.setReal, [999_999], [1.0])
    before = inst.get(input_name)
    for bad in (math.nan, math.inf, -math.inf):
        refused(fmu.setReal, [inst.vr[input_name]], [bad])
        assert inst.get(input_name) == before, "a refused value must not be taken"
        fmu.reset()
        inst.initialize()
    refused_then_reset(inst, fmu.setReal, [inst.vr[output_name]], [0.0])   # outputs are not settable
    # Null pointers through the raw entry points.
    vrs = (fmi2ValueReference * 1)(inst.vr[output_name])
    refused_then_reset(inst, fmu.fmi2GetReal, fmu.component, vrs, 1, None)
    refused_then_reset(inst, fmu.fmi2SetReal, fmu.component, None, 1, (fmi2Real * 1)(0.0))
    for step in (0.0, -1e-3, math.nan, math.inf):
        refused_then_reset(inst, fmu.doStep, 0.0, step)
    refused_then_reset(inst, fmu.doStep, 0.5, 1e-3)   # a communication point that is not the FMU's time
    inst.steps_then_frees(output_name)


def test_double_free_is_harmless(case):
    fmu_path, unzipdir, _, output_name = case
    first = Instance(fmu_path, unzipdir, "first")
    other = Instance(fmu_path, unzipdir, "other")
    component = first.fmu.component
    first.fmu.fmi2FreeInstance(component)
    first.fmu.fmi2FreeInstance(component)   # the freed pointer again: ignored, no crash
    other.initialize()                        # the other instance is untouched
    other.steps_then_frees(output_name)


def test_hundred_instances_and_two_threads(case):
    fmu_path, unzipdir, input_name, output_name = case
    instances = [Instance(fmu_path, unzipdir, f"i{k}") for k in range(100)]
    for k, inst in enumerate(instances):
        inst.initialize({input_name: 0.01 * k})
    for inst in instances:
        inst.fmu.doStep(0.0, 1e-3)
    # Each instance keeps its own input: no state shared between them.
    assert [inst.get(input_name) for inst in instances] == [0.01 * k for k in range(100)]

    def run(inst, results, slot):
        t = 1e-3
        for _ in range(2000):
            inst.fmu.doStep(t, 1e-3)
            t += 1e-3
        results[slot] = inst.get(output_name)

    # Two threads stepping their own instance at once (ctypes releases the GIL in the calls)
    # give what a fresh instance with the same input gives stepped alone.
    pair = (instances[10], instances[20])
    threaded = [None, None]
    threads = [threading.Thread(target=run, args=(pair[k], threaded, k)) for k in range(2)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    for k, inst in enumerate(pair):
        twin = Instance(fmu_path, unzipdir, f"twin{k}")
        twin.initialize({input_name: inst.get(input_name)})
        twin.fmu.doStep(0.0, 1e-3)
        alone = [None]
        run(twin, alone, 0)
        assert threaded[k] is not None and threaded[k] == alone[0], f"thread {k}: {threaded[k]} != {alone[0]}"
        twin.fmu.terminate()
        twin.fmu.fmi2FreeInstance(twin.fmu.component)
    for inst in instances:
        inst.fmu.terminate()
        inst.fmu.fmi2FreeInstance(inst.fmu.component)
