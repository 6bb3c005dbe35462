<?xml version="1.0" encoding="utf-8"?>
<!-- The Cornell box of cornell-box.xml rendered by radiosity (radiant's own integrator, not a
     Mitsuba 3 plugin). The solution is view independent: solve once and save it,
         radiant render scenes/cornell-box-radiosity.xml -D save=cbox.radsol -o a.exr
     then render other cameras from the file without solving again,
         radiant render scenes/cornell-box-radiosity.xml -D load=cbox.radsol -D eye=0.6,1.2,4 -o b.exr
     A scene changed in its geometry, materials, lights or max_depth refuses the file. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="256"/>
    <default name="filter" value="gaussian"/>
    <default name="max_depth" value="-1"/>
    <default name="max_edge" value="0.05"/>
    <default name="solver" value="hierarchical"/>
    <default name="display" value="gather"/>
    <default name="save" value=""/>
    <default name="load" value=""/>
    <default name="eye" value="0, 1, 6.8"/>

    <integrator type="radiosity">
        <integer name="max_depth" value="$max_depth"/>
        <string name="solver" value="$solver"/>
        <string name="display" value="$display"/>
        <float name="max_edge" value="$max_edge"/>
        <string name="save_solution" value="$save"/>
        <string name="load_solution" value="$load"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="19.5"/>
        <transform name="to_world">
            <lookat origin="$eye" target="0, 1, 0" up="0, 1, 0"/>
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
