# One render split over an Indexed Job: pod i renders samples task_range(SPP, TASKS, i) of the scene
# (tools/slurm/task_range.sh, the mapping Slurm uses) into a partial on the shared volume.
#   kubectl apply -f tools/k8s/render-job.yaml
#   kubectl wait --for=condition=complete --timeout=1h job/curtain-render
#   kubectl apply -f tools/k8s/merge-job.yaml        (Kubernetes Jobs have no afterok: wait first)
# TASKS must equal spec.completions. The image is expected to hold the curtain binary on PATH, this
# repository's tools/ under /opt/curtain/tools and a Vulkan driver; the claim "curtain-render"
# is a ReadWriteMany volume holding the scene and the output.
apiVersion: batch/v1
kind: Job
metadata:
  name: curtain-render
spec:
  completionMode: Indexed
  completions: 4
  parallelism: 4
  backoffLimitPerIndex: 2  # Kubernetes >= 1.29; drop on older clusters
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: render
          image: curtain:latest
          command: ["/opt/curtain/tools/k8s/entry.sh", "render"]
          env:
            - name: SCENE
              value: /data/scenes/soft_shadows.json
            - name: SPP
              value: "1024"
            - name: TASKS
              value: "4"
            - name: OUTDIR
              value: /data/out/soft_shadows
            - name: RENDER_OPTIONS
              value: "--size 1920x1080"
          resources:
            requests:
              cpu: "1"
          volumeMounts:
            - name: data
              mountPath: /data
      volumes:
        - name: data
          persistentVolumeClaim:
            claimName: curtain-render
