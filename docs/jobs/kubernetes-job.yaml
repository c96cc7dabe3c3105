# A Kubernetes indexed job rendering a batch in 16 parts: each pod gets JOB_COMPLETION_INDEX, and
# LIGHTHOUSE_SHARD_COUNT says how many parts there are (lighthouse/shards.py). The scenes and the
# renders (and the wheel, built with `python -m build`) live on a shared volume; --skip-existing
# makes a retried pod keep the finished images.
apiVersion: batch/v1
kind: Job
metadata:
  name: lighthouse-render
spec:
  completionMode: Indexed
  completions: 16
  parallelism: 8
  backoffLimitPerIndex: 3
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: render
          image: python:3.11-slim
          command: ["sh", "-c"]
          args:
            - >-
              apt-get update && apt-get install -y --no-install-recommends libegl1 libegl-mesa0 libgl1-mesa-dri &&
              pip install /data/lighthouse_shader-0.1.0-py3-none-any.whl &&
              lighthouse render /data/scenes/*.yaml -o /data/renders/ --shard auto --skip-existing
          env:
            - name: LIGHTHOUSE_SHARD_COUNT
              value: "16"
          resources:
            requests: {cpu: "2", memory: 2Gi}
          volumeMounts:
            - {name: data, mountPath: /data}
      volumes:
        - name: data
          persistentVolumeClaim: {claimName: lighthouse-data}
