import pytest


def pytest_addoption(parser):
    parser.addoption("--midair-cli", default=None, help="path of the midair binary (CLI JSON comparisons)")


@pytest.fixture(scope="session")
def cli(request):
    path = request.config.getoption("--midair-cli")
    if not path:
        pytest.skip("no --midair-cli given")
    return path
