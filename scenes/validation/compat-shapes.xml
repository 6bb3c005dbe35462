<?xml version="1.0" encoding="utf-8"?>
<!-- Mitsuba-compatibility shapes: an open `cylinder` (two-sided, so its inside shows), the two
     meshes of a `serialized` file (shape_index 0: a tetrahedron with vertex normals; 1: a
     double-precision bumpy grid whose normals the reader computes, once smooth and once with
     face_normals), a low-poly OBJ without normals (smooth and face_normals), and three
     `instance`s of one `shapegroup` (a sphere and the OBJ), one under a non-uniform scale that
     turns the sphere into an ellipsoid. Meshes: tools/write_serialized.py. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>
    <default name="max_depth" value="4"/>

    <integrator type="path">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world"><lookat origin="0, 4.5, 6" target="0, 0.3, -0.3" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <bsdf type="diffuse" id="grey"><rgb name="reflectance" value="0.6"/></bsdf>
    <bsdf type="diffuse" id="blue"><rgb name="reflectance" value="0.2, 0.35, 0.8"/></bsdf>
    <bsdf type="diffuse" id="orange"><rgb name="reflectance" value="0.85, 0.45, 0.15"/></bsdf>
    <bsdf type="diffuse" id="green"><rgb name="reflectance" value="0.25, 0.7, 0.3"/></bsdf>

    <shape type="rectangle">
        <transform name="to_world"><scale value="6"/><rotate x="1" angle="-90"/></transform>
        <ref id="grey"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="6"/><translate z="-2.5"/></transform>
        <ref id="grey"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="1.5" y="1" z="1"/><rotate x="1" angle="90"/><translate y="4.5" z="0.5"/></transform>
        <emitter type="area"><rgb name="radiance" value="9, 8.5, 8"/></emitter>
    </shape>

    <shape type="cylinder">
        <point name="p0" value="-2.1, 0, -0.6"/>
        <point name="p1" value="-2.1, 1.3, -0.9"/>
        <float name="radius" value="0.45"/>
        <bsdf type="twosided"><ref id="orange"/></bsdf>
    </shape>

    <shape type="serialized">
        <string name="filename" value="../meshes/shapes.serialized"/>
        <transform name="to_world"><scale value="0.45"/><rotate y="1" angle="20"/><translate x="-0.6" y="0.45" z="-0.2"/></transform>
        <ref id="blue"/>
    </shape>
    <shape type="serialized">
        <string name="filename" value="../meshes/shapes.serialized"/>
        <integer name="shape_index" value="1"/>
        <transform name="to_world"><scale value="0.75"/><rotate x="1" angle="-50"/><translate x="1.7" y="0.75" z="1.1"/></transform>
        <ref id="green"/>
    </shape>
    <shape type="serialized">
        <string name="filename" value="../meshes/shapes.serialized"/>
        <integer name="shape_index" value="1"/>
        <boolean name="face_normals" value="true"/>
        <transform name="to_world"><scale value="0.6"/><rotate x="1" angle="-60"/><translate x="1.0" y="0.65" z="-0.5"/></transform>
        <ref id="green"/>
    </shape>
    <shape type="obj">
        <string name="filename" value="../meshes/lowpoly.obj"/>
        <transform name="to_world"><scale value="0.7"/><rotate z="1" angle="15"/><translate x="-1.7" y="0.7" z="1.3"/></transform>
        <ref id="blue"/>
    </shape>
    <shape type="obj">
        <string name="filename" value="../meshes/lowpoly.obj"/>
        <boolean name="face_normals" value="true"/>
        <transform name="to_world"><scale value="0.7"/><rotate z="1" angle="15"/><translate x="0.05" y="0.7" z="1.4"/></transform>
        <ref id="blue"/>
    </shape>

    <shape type="shapegroup" id="pair">
        <shape type="sphere">
            <float name="radius" value="0.35"/>
            <point name="center" value="0, 0.35, 0"/>
            <ref id="orange"/>
        </shape>
        <shape type="obj">
            <string name="filename" value="../meshes/lowpoly.obj"/>
            <transform name="to_world"><scale value="0.25"/><translate x="0.6" y="0.25"/></transform>
            <ref id="green"/>
        </shape>
    </shape>
    <shape type="instance">
        <ref id="pair"/>
        <transform name="to_world"><translate x="0.2" y="0" z="-0.6"/></transform>
    </shape>
    <shape type="instance">
        <ref id="pair"/>
        <transform name="to_world"><rotate y="1" angle="-70"/><translate x="1.2" z="-1.4"/></transform>
    </shape>
    <shape type="instance">
        <ref id="pair"/>
        <transform name="to_world"><scale x="1.8" y="0.7" z="1"/><rotate y="1" angle="30"/><translate x="-0.9" y="0" z="-1.7"/></transform>
    </shape>
</scene>
