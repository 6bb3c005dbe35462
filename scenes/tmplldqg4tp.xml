<?xml version="1.0" encoding="utf-8"?>
<!-- The classic Cornell box: the room spans [-1,1] x [0,2] x [-1,1] (y up, open towards +z),
     with the reflectances and light of the widely used Mitsuba/pbrt version of the scene.
     Walls are rectangles, the blocks cubes, and the light an OBJ quad. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="256"/>
    <!-- The validation list renders it with filter=box, so that pixels are independent. -->
    <default name="filter" value="gaussian"/>
    <default name="max_depth" value="8"/>
    <default name="hide_emitters" value="false"/>

    <integrator type="radiosity"><string name="solver" value="progressive"/><float name="max_edge" value="0.2"/><float name="residual" value="1e-2"/>
        <integer name="max_depth" value="$max_depth"/>
        <boolean name="hide_emitters" value="$hide_emitters"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="19.5"/>
        <transform name="to_world">
            <lookat origin="0, 1, 6.8" target="0, 1, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/>
            <integer name="height" value="$res"/>
            <rfilter type="$filter"/>
        </film>
    </sensor>

    <bsdf type="diffuse" id="white">
        <rgb name="reflectance" value="0.725, 0.71, 0.68"/>
    </bsdf>
    <bsdf type="diffuse" id="red">
        <rgb name="reflectance" value="0.63, 0.065, 0.05"/>
    </bsdf>
    <bsdf type="diffuse" id="green">
        <rgb name="reflectance" value="0.14, 0.45, 0.091"/>
    </bsdf>

    <shape type="obj" id="light">
        <string name="filename" value="meshes/cbox-light.obj"/>
        <ref id="white"/>
        <emitter type="area">
            <rgb name="radiance" value="17, 12, 4"/>
        </emitter>
    </shape>

    <shape type="rectangle" id="floor">
        <transform name="to_world">
            <rotate x="1" angle="-90"/>
        </transform>
        <ref id="white"/>
    </shape>
    <shape type="rectangle" id="ceiling">
        <transform name="to_world">
            <rotate x="1" angle="90"/>
            <translate y="2"/>
        </transform>
        <ref id="white"/>
    </shape>
    <shape type="rectangle" id="back">
        <transform name="to_world">
            <translate y="1" z="-1"/>
        </transform>
        <ref id="white"/>
    </shape>
    <shape type="rectangle" id="red-wall">
        <transform name="to_world">
            <rotate y="1" angle="90"/>
            <translate x="-1" y="1"/>
        </transform>
        <ref id="red"/>
    </shape>
    <shape type="rectangle" id="green-wall">
        <transform name="to_world">
            <rotate y="1" angle="-90"/>
            <translate x="1" y="1"/>
        </transform>
        <ref id="green"/>
    </shape>

    <shape type="cube" id="short-box">
        <transform name="to_world">
            <scale value="0.3"/>
            <rotate y="1" angle="-17"/>
            <translate x="0.335" y="0.3" z="0.38"/>
        </transform>
        <ref id="white"/>
    </shape>
    <shape type="cube" id="tall-box">
        <transform name="to_world">
            <scale x="0.3" y="0.6" z="0.3"/>
            <rotate y="1" angle="18.25"/>
            <translate x="-0.33" y="0.6" z="-0.28"/>
        </transform>
        <ref id="white"/>
    </shape>
</scene>
