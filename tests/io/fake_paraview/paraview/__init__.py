# Stand-in for ParaView's `paraview` package, to run crater_state.py where ParaView cannot
# be installed (it conflicts with libvtk9-dev): it checks the script runs end to end and
# records what it asks for. It does not check ParaView's behaviour.


class _Compatibility:
    major = None
    minor = None


compatibility = _Compatibility()
