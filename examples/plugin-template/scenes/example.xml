<?xml version="1.0" encoding="utf-8"?>
<!-- The template's plugins at work: a tinted sphere on a floor under an area light.
     radiant render scenes/example.xml --plugin-path build/plugins -o example.exr -->
<scene version="3.0.0">
    <integrator type="example_direct"><integer name="emitter_samples" value="2"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 2, 6" target="0, 0.6, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="16"/></sampler>
        <film type="hdrfilm"><integer name="width" value="96"/><integer name="height" value="72"/></film>
    </sensor>
    <shape type="rectangle">
        <transform name="to_world"><scale value="4"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="example_diffuse"><rgb name="reflectance" value="0.7"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" value="0, 0.8, 0"/><float name="radius" value="0.8"/>
        <bsdf type="example_diffuse"><rgb name="reflectance" value="0.8"/><rgb name="tint" value="1, 0.5, 0.2"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="1"/><rotate x="1" angle="90"/><translate y="4"/></transform>
        <emitter type="area"><rgb name="radiance" value="8"/></emitter>
    </shape>
</scene>
