# A reflect-render sequence as a Kubernetes Indexed Job: one pod per chunk of
# frames, the chunk chosen by the pod's completion index.
#
#   kubectl apply -f scripts/farm/kubernetes-indexed-job.yaml
#   kubectl get job reflect-render -o jsonpath='{.status.completedIndexes} {.status.failedIndexes}'
#
# Needs Kubernetes 1.29 or later (backoffLimitPerIndex and the FailIndex
# action are beta, on by default, from 1.29; GA in 1.33).
#
# Before applying, set:
#  - FRAME_FIRST, FRAME_LAST and CHUNK_SIZE below, and completions to the
#    number of chunks, ceil((FRAME_LAST - FRAME_FIRST + 1) / CHUNK_SIZE)
#    (240 frames in chunks of 10: 24). Kubernetes does not tell a pod how
#    many completions there are, so it cannot check them: too few leave the
#    last frames unrendered, too many give indexes with nothing to do (they
#    say so and succeed). tests/farm/templates_test.py checks these numbers.
#  - parallelism: how many chunks render at once.
#  - image: one with reflect-render on PATH (the project's .deb installed;
#    mesa-vulkan-drivers for lavapipe, or the GPU vendor's Vulkan driver
#    and a GPU resource limit below).
#  - SCENE (empty: the built-in default scene) and OUTPUT (its folder is
#    made if missing), on the volume mounted at /data (the claim render-data: a ReadWriteMany volume, since
#    pods on different nodes write to it at once).
#  - args: reflect-render's options, one list item each (no shell quoting).
#
# Each pod runs, with i = JOB_COMPLETION_INDEX,
#   first = FRAME_FIRST + i * CHUNK_SIZE, last = min(FRAME_LAST, first + CHUNK_SIZE - 1)
#   reflect-render [SCENE] -o OUTPUT ARGS... --frames first-last --skip-existing
# and exits with reflect-render's status. --skip-existing makes a retried
# index render only the frames its failed pod did not finish (images are
# written under a temporary name and renamed into place, so a file that is
# there is complete, and frame n is the same bytes whichever pod renders it).
#
# Retries follow reflect-render's exit status (podFailurePolicy below): 4, a
# failure of the machine (a lost device, memory exhausted, a full disk),
# and a pod killed for memory (137) are retried, up to backoffLimitPerIndex
# times for that index; 2, a usage error, is the same in every pod and
# fails the whole Job at once; 1 (bad input) and 3 (validation messages)
# fail that index without a retry, and the others go on; a pod evicted,
# preempted or on a drained node is retried without counting.
apiVersion: batch/v1
kind: Job
metadata:
  name: reflect-render
  labels:
    app.kubernetes.io/name: reflect-render
spec:
  completionMode: Indexed
  completions: 24
  parallelism: 8
  # Retries per chunk (restartPolicy Never is required for it); with it set,
  # the Job-wide backoffLimit no longer caps the retries of all indexes.
  backoffLimitPerIndex: 3
  # Stop the Job once this many chunks have failed for good.
  maxFailedIndexes: 4
  podFailurePolicy:
    rules:
      - action: FailJob
        onExitCodes:
          containerName: render
          operator: In
          values: [2]
      - action: FailIndex
        onExitCodes:
          containerName: render
          operator: In
          values: [1, 3]
      - action: Ignore
        onPodConditions:
          - type: DisruptionTarget
      # Any other failure (4, 137, 143, ...) counts against
      # backoffLimitPerIndex: the index is retried.
  template:
    metadata:
      labels:
        app.kubernetes.io/name: reflect-render
    spec:
      restartPolicy: Never
      containers:
        - name: render
          image: registry.example.com/reflect-render:latest
          env:
            - name: FRAME_FIRST
              value: "1"
            - name: FRAME_LAST
              value: "240"
            - name: CHUNK_SIZE
              value: "10"
            - name: SCENE
              value: "/data/scenes/shot 010/shot.gltf"
            - name: OUTPUT
              value: "/data/frames/{scene}_{frame:04}.png"
          command:
            - /bin/sh
            - -c
            - |
              set -eu
              # JOB_COMPLETION_INDEX is set by the Job controller (Indexed mode).
              index=$JOB_COMPLETION_INDEX
              first=$((FRAME_FIRST + index * CHUNK_SIZE))
              last=$((first + CHUNK_SIZE - 1))
              [ "$last" -le "$FRAME_LAST" ] || last=$FRAME_LAST
              if [ "$first" -gt "$FRAME_LAST" ]; then
                echo "index $index: no frames past $FRAME_LAST (completions is larger than the chunks)" >&2
                exit 0
              fi
              echo "index $index: frames $first-$last on $(uname -n)" >&2
              # A fresh volume has no folder for the frames yet (one named
              # after the scene or camera is reflect-render's to check).
              case ${OUTPUT%/*} in
                *'{'*) ;;
                *) mkdir -p "${OUTPUT%/*}" ;;
              esac
              # exec: the pod's exit status is reflect-render's, for podFailurePolicy.
              exec reflect-render ${SCENE:+"$SCENE"} -o "$OUTPUT" "$@" --frames "$first-$last" --skip-existing
            # $0 of the script above; args below are its "$@".
            - reflect-render-chunk
          args: ["--width", "1920", "--height", "1080"]
          volumeMounts:
            - name: data
              mountPath: /data
          resources:
            requests:
              cpu: "2"
              memory: 2Gi
            # With a GPU and its device plugin, e.g.:
            # limits:
            #   nvidia.com/gpu: 1
      volumes:
        - name: data
          persistentVolumeClaim:
            claimName: render-data
