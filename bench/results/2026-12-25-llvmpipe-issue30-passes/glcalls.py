import json, subprocess, sys
import sys; old, new = sys.argv[1], sys.argv[2] # release breach-headless of the old and the new commit
import os; src = os.path.dirname(os.path.abspath(__file__)) + "/../../.."; S = src + "/../shared/scenes/"; L = src + "/assets/lights/"
cases=[("syn","synthetic:objects=2000,meshes=10,seed=1","gltf",[]),
 ("syn-lights","synthetic:objects=2000,meshes=10,seed=1,lights=20","gltf",[]),
 ("sponza-20",S+"dabrovic-sponza/sponza.gltf","eye=-12,3,0,target=10,5,0,yfov=60",["--lights",L+"dabrovic-sponza.json"]),
 ("truck",S+"cesium-milk-truck/CesiumMilkTruck.gltf","eye=4,2.2,6,target=0,1,0",[]),
 ("dungeon",S+"dungeon/level-dungeon.gltf","auto",[]),
 ("wall",src + "/assets/scenes/occlusion-wall.gltf","gltf",[])]
var=[[],["--cull","occlusion"],["--renderer","expand","--shadows","off"],["--renderer","instanced"],["--renderer","mdi-cpu"],["--renderer","direct"],["--debug","shadow-atlas"]]
print("case variant old new passes(new)")
for n,spec,cam,extra in cases:
  for v in var:
    r={}
    for tag,b in (("old",old),("new",new)):
      p=subprocess.run([b,"--scene",spec,"--camera",cam,"--size","320x240","--frames","4","--quiet","--report",f"/tmp/{tag}.json"]+extra+v,capture_output=True,text=True)
      if p.returncode: r[tag]=("rc%d"%p.returncode,[]); continue
      f=json.load(open(f"/tmp/{tag}.json"))["frames"][-1]; r[tag]=(f["gl_calls"],f["passes"])
    print(n," ".join(v) or "-", r["old"][0], r["new"][0], ",".join(x.split(".")[0] for x in r["new"][1]))
