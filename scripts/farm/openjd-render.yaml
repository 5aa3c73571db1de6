# A reflect-render sequence as an Open Job Description job (the template
# format of AWS Deadline Cloud): one step whose tasks are chunks of frames,
# each chunk one reflect-render process.
#
# With Deadline Cloud, put this file as template.yaml in a job bundle folder
# and submit it:
#
#   deadline bundle submit BUNDLE_DIR -p SceneFile="shots/shot 010.glb" \
#       -p Frames=1-240 -p ChunkSize=10 -p OutputDir=frames
#
# or run it on this machine with the openjd CLI (openjd-cli):
#
#   openjd run scripts/farm/openjd-render.yaml --step Render \
#       -p SceneFile="$PWD/scenes/default/default.gltf" -p Frames=1-48 -p ChunkSize=12 -p OutputDir="$PWD/frames"
#
# Frames takes reflect-render's frame list form, which is Open Job
# Description's range expression too: 1-240, 1-240:2, 1-30,35,40-50. The
# step's Frame parameter is a CHUNK[INT] (the TASK_CHUNKING extension): the
# scheduler cuts Frames into chunks of ChunkSize frames (or, where it
# supports targetRuntimeSeconds, sizes them to take about that long), and
# each chunk reaches the script as a range expression, "11-20" or, with
# rangeConstraint NONCONTIGUOUS, "1-3,5,7-20:2", which reflect-render's
# --frames reads as it is. NONCONTIGUOUS lets a stepped or gappy Frames
# make full chunks (CONTIGUOUS would cut 1-240:2 into single frames).
#
# The script runs
#   RenderCommand SceneFile -o OutputDir/OutputPattern --frames CHUNK
#       --skip-existing --width Width --height Height --aa AntiAliasing
# Its parameters reach it as separate arguments, never pasted into the
# script's text, so paths with spaces or quotes pass through unharmed.
# --skip-existing makes a retried task render only the frames its failed
# run did not finish (each image is written under a temporary name and
# renamed into place, and frame n is the same bytes whichever task renders
# it). The task's exit status is reflect-render's: 0 done; 1 bad input, 2 a
# usage error, 3 validation messages, none of which a retry helps; 4 a
# failure of the machine (a lost device, memory exhausted, a full disk),
# which a retry on another worker may not meet. The template cannot choose
# retries by exit status: Deadline Cloud retries any failed task up to the
# job's maxRetriesPerTask (a submission setting).
specificationVersion: 'jobtemplate-2023-09'
extensions:
  - TASK_CHUNKING
name: 'reflect-render {{Param.Frames}}'
description: Renders a glTF scene's animation with reflect-render, in chunks of frames.
parameterDefinitions:
  - name: SceneFile
    type: PATH
    objectType: FILE
    dataFlow: IN
    description: The glTF scene (.gltf or .glb), with the files it refers to beside it.
    userInterface:
      control: CHOOSE_INPUT_FILE
      label: Scene
      fileFilters:
        - label: glTF scenes
          patterns: ['*.gltf', '*.glb']
  - name: Frames
    type: STRING
    default: '1-240'
    description: The frames to render (1-240, 1-240:2, 1-30,35,40-50); frame n is at n / FPS seconds.
    minLength: 1
  - name: ChunkSize
    type: INT
    default: 10
    minValue: 1
    maxValue: 150
    description: Frames per task; each task sets up the scene and the device once.
  - name: Fps
    type: INT
    default: 30
    minValue: 1
    description: Frames a second of scene time.
  - name: OutputDir
    type: PATH
    objectType: DIRECTORY
    dataFlow: OUT
    default: frames
    description: The folder for the images (made if missing).
    userInterface:
      control: CHOOSE_DIRECTORY
      label: Output folder
  - name: OutputPattern
    type: STRING
    default: '{scene}_{frame:04}.png'
    description: >-
      The image files' names: {scene} (the scene file's name), {frame} and
      {frame:04} (zero-padded); the extension chooses the format (.png, .jpg, .tif).
    minLength: 1
  - name: Width
    type: INT
    default: 1920
    minValue: 1
  - name: Height
    type: INT
    default: 1080
    minValue: 1
  - name: AntiAliasing
    type: STRING
    default: msaa4
    allowedValues: [none, fxaa, msaa2, msaa4, msaa8, ssaa2, ssaa4]
  - name: RenderCommand
    type: STRING
    default: reflect-render
    description: The reflect-render to run on the workers (a name on PATH, or a full path).
    minLength: 1
steps:
  - name: Render
    parameterSpace:
      taskParameterDefinitions:
        - name: Frame
          type: CHUNK[INT]
          range: '{{Param.Frames}}'
          chunks:
            defaultTaskCount: '{{Param.ChunkSize}}'
            rangeConstraint: NONCONTIGUOUS
    script:
      actions:
        onRun:
          command: bash
          args:
            - '{{Task.File.RenderChunk}}'
            - '{{Param.RenderCommand}}'
            - '{{Param.SceneFile}}'
            - '{{Param.OutputDir}}'
            - '{{Param.OutputPattern}}'
            - '{{Task.Param.Frame}}'
            - '{{Param.Fps}}'
            - '{{Param.Width}}'
            - '{{Param.Height}}'
            - '{{Param.AntiAliasing}}'
      embeddedFiles:
        - name: RenderChunk
          filename: render-chunk.sh
          type: TEXT
          data: |
            set -euo pipefail
            render=$1 scene=$2 output_dir=$3 pattern=$4 frames=$5 fps=$6 width=$7 height=$8 aa=$9
            mkdir -p -- "$output_dir"
            echo "frames $frames of $scene on $(uname -n)"
            # exec: the task's exit status is reflect-render's.
            exec "$render" "$scene" -o "$output_dir/$pattern" --frames "$frames" --skip-existing \
              --fps "$fps" --width "$width" --height "$height" --aa "$aa"
