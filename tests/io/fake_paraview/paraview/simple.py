# Records the paraview.simple calls crater_state.py makes (see __init__.py). Only the
# functions the script may use exist here, and each proxy accepts only the properties
# and methods ParaView 5.11 gives it (names as in ParaView's Python traces), so a
# misspelt function, property or method fails.
import json
import os

calls = []

PROPERTIES = {
    'PVDReader': {'FileName'},
    'Threshold': {'Scalars', 'LowerThreshold', 'UpperThreshold', 'ThresholdMethod'},
    'Shrink': {'ShrinkFactor'},
    'CellDatatoPointData': {'ProcessAllArrays', 'PassCellData'},
    'ExtractSurface': set(),
    'Tube': {'Scalars', 'Vectors', 'VaryRadius', 'Radius', 'RadiusFactor', 'NumberofSides', 'Capping'},
    'Display': {'Representation', 'ShaderPreset', 'ScaleByArray', 'SetScaleArray', 'UseScaleFunction', 'GaussianRadius',
                'Opacity', 'ColorArrayName', 'LookupTable', 'DiffuseColor'},
    'RenderView': {'InteractionMode', 'CameraPosition', 'CameraFocalPoint', 'CameraViewUp', 'ViewSize'},
    'LookupTable': set(),
    'AnimationScene': set(),
}
METHODS = {
    'Display': {'SetRepresentationType', 'RescaleTransferFunctionToDataRange', 'SetScalarBarVisibility'},
    'RenderView': {'ResetCamera'},
    'LookupTable': {'ApplyPreset'},
    'AnimationScene': {'UpdateAnimationUsingDataTimeSteps'},
}


class Proxy:
    def __init__(self, kind, **properties):
        object.__setattr__(self, 'kind', kind)
        object.__setattr__(self, 'properties', {})
        for name, value in properties.items():
            setattr(self, name, value)
        calls.append(self)

    def __setattr__(self, name, value):
        if name not in PROPERTIES[self.kind] | {'registrationName', 'Input'}:
            raise AttributeError('%s has no property %s' % (self.kind, name))
        self.properties[name] = value

    def __getattr__(self, name):
        if name in self.properties:
            return self.properties[name]
        if name in PROPERTIES[self.kind]:
            return None
        if name in METHODS.get(self.kind, ()):
            return lambda *args, **kw: self.properties.setdefault('calls', []).append([name, list(map(str, args))])
        raise AttributeError('%s has no attribute %s' % (self.kind, name))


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
    return Proxy('Display', registrationName='display of ' + str(source.properties.get('registrationName')))


def ColorBy(display, array):
    display.properties['ColorBy'] = list(array)


def GetColorTransferFunction(name):
    return Proxy('LookupTable', registrationName=name)


def SetActiveSource(source):
    pass


def Render(view=None):
    record = os.environ.get('FAKE_PARAVIEW_RECORD')
    if record:
        with open(record, 'w') as out:
            json.dump([{'kind': p.kind, **p.properties} for p in calls], out, default=str)


def SaveScreenshot(path, view=None, **options):
    pass
