# The merge of render-job.yaml's partials into /data/out/soft_shadows/image.{png,exr}; apply it once
# job/curtain-render is complete. SPP, TASKS and OUTDIR must match render-job.yaml.
apiVersion: batch/v1
kind: Job
metadata:
  name: curtain-merge
spec:
  completions: 1
  backoffLimit: 0
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: curtain:latest
          command: ["/opt/curtain/tools/k8s/entry.sh", "merge"]
          env:
            - name: SPP
              value: "1024"
            - name: TASKS
              value: "4"
            - name: OUTDIR
              value: /data/out/soft_shadows
          volumeMounts:
            - name: data
              mountPath: /data
      volumes:
        - name: data
          persistentVolumeClaim:
            claimName: curtain-render
