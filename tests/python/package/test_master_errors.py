"""The master's errors: an FMU's refusal comes back as a SimulationError that names the
component, its FMU, the FMI call and the FMU's own message."""

import pytest

from stewart_cosim.cosim import ssp

from stewart_cosim.system import ssp_writer
from stewart_cosim.cosim.master import Master, SimulationError

pytestmark = pytest.mark.needs_fmus("Trajectory", "StewartPlatform", "PDFC")


@pytest.fixture(scope="module")
def system():
    return ssp.load_system(ssp_writer.build_ssp("PDFC"))


def test_parameters_refused_at_initialization_name_the_component_and_the_rule(system):
    # The Trajectory keeps its reference inside the controllers' input range (±100 m).
    trajectory = {"amplitude[3]": 400.0, "frequency[3]": 1.0}
    with pytest.raises(SimulationError) as e:
        Master(system, parameters={"trajectory": trajectory}).run(0.1)
    message = str(e.value)
    assert message.startswith("trajectory (Trajectory.fmu): fmi2ExitInitializationMode returned Error: ")
    assert "amplitude[3] + |offset[3]| = 400 is invalid: it must be <= 100" in message


def test_a_value_out_of_range_names_the_variable_and_its_minimum(system):
    with pytest.raises(SimulationError) as e:
        Master(system, parameters={"platform": {"V_0A": 1e-8}}).run(0.1)
    message = str(e.value)
    assert message.startswith("platform (StewartPlatform.fmu): setting V_0A = 1e-08 returned Error: ")
    assert "below its minimum" in message
