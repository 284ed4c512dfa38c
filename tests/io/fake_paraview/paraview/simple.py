# Records the paraview.simple calls crater_state.py makes (see __init__.py). Only the
# functions the script may use exist here, so a misspelt one fails with NameError.
import json
import os

calls = []


class Proxy:
    def __init__(self, kind, **properties):
        object.__setattr__(self, 'kind', kind)
        object.__setattr__(self, 'properties', dict(properties))
        calls.append(self)

    def __setattr__(self, name, value):
        self.properties[name] = value

    def __getattr__(self, name):
        if name in self.properties:
            return self.properties[name]
        if name in ('LowerThreshold', 'UpperThreshold', 'ThresholdMethod'):
            return None   # ParaView 5.11 Threshold has these
        if name[0].isupper() and name[:3] in ('Set', 'Res', 'App', 'Upd'):
            return lambda *args, **kw: self.properties.setdefault('calls', []).append([name, list(map(str, args))])
        raise AttributeError(name)


def _source(kind):
    def make(registrationName=None, Input=None, **properties):
        p = Proxy(kind, registrationName=registrationName, **properties)
        if Input is not None:
            p.properties['Input'] = Input.properties.get('registrationName')
        return p
    return make


PVDReader = _source('PVDReader')
Threshold = _source('Threshold')
Shrink = _source('Shrink')
CellDatatoPointData = _source('CellDatatoPointData')
ExtractSurface = _source('ExtractSurface')
Tube = _source('Tube')


def GetAnimationScene():
    return Proxy('AnimationScene')


def GetActiveViewOrCreate(kind):
    return Proxy(kind)


def Show(source, view):
    return Proxy('Display', source=source.properties.get('registrationName'))


def ColorBy(display, array):
    display.properties['ColorBy'] = list(array)


def GetColorTransferFunction(name):
    return Proxy('LookupTable', array=name)


def SetActiveSource(source):
    pass


def Render(view=None):
    record = os.environ.get('FAKE_PARAVIEW_RECORD')
    if record:
        with open(record, 'w') as out:
            json.dump([{'kind': p.kind, **p.properties} for p in calls], out, default=str)


def SaveScreenshot(path, view=None, **options):
    pass
